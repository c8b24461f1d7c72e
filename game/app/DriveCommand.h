#pragma once
// `handdrive drive`: scripted or autopilot drives, headless (as fast as possible, or rendered offscreen
// with --screenshot T:FILE / --record FILE) or in a window without --headless (game/app/GameLoop.h).

namespace CLI {
class App;
}

namespace hd {

/// Registers the `drive` subcommand on the application.
void addDriveCommand(CLI::App& app);

}  // namespace hd
