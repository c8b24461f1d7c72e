#pragma once
// `handdrive drive`: scripted or autopilot drives. Headless for now; the windowed game, screenshots and
// recording are added to the same subcommand by the renderer (they reuse DriveSession).

namespace CLI {
class App;
}

namespace hd {

/// Registers the `drive` subcommand on the application.
void addDriveCommand(CLI::App& app);

}  // namespace hd
