#pragma once
// `handdrive play`: the keyboard/gamepad game in a window (default when a display is present), or,
// with --headless or without a display, an autopilot drive rendered offscreen to screenshots/video.

#include <filesystem>

namespace CLI {
class App;
}

namespace hd {

/// Registers the `play` subcommand.
void addPlayCommand(CLI::App& app);

/// What `handdrive` with no arguments should do: the keyboard game in a window if DISPLAY is set,
/// else a headless autopilot lap rendered to out/drive.mp4 (plus out/drive_telemetry.csv when the
/// simulation's telemetry is available). Returns the process exit code.
int runDefaultGame(const std::filesystem::path& dataDir);

}  // namespace hd
