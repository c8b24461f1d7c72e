#pragma once
// `handdrive track`: runs the tracker over a video file or a camera and writes the MotionCsv
// (and optionally an overlay video showing parts, support rings and chains).

namespace CLI {
class App;
}

namespace hd {

/// Registers the `track` subcommand on the application.
void addTrackCommand(CLI::App& app);

}  // namespace hd
