#pragma once
// `handdrive track`: runs the tracker over a video file or a camera and writes the MotionCsv
// (and optionally an overlay video showing parts, support rings and chains).

#include <CLI/CLI.hpp>

/// Registers the `track` subcommand on the application.
void addTrackCommand(CLI::App& app);
