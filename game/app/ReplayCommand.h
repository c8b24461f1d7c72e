#pragma once
// `handdrive replay FILE`: plays a motion recording (`--record-motion`, MOTION_RECORDING.md) back
// into a fresh simulation, by tick, so its telemetry is byte-identical to the drive that recorded
// it: headless as fast as possible (--headless, or without a display), rendered offscreen to
// --record / --screenshot, or in a window. A damaged or truncated recording plays up to the damage
// and then says, in one line, where it stopped.
//
// Exit codes: 0 when something was played (also up to damage); 2 when nothing could be (no such
// file, not a recording, a wrong version, a bad header); 1 when the track or car cannot be loaded.

namespace CLI {
class App;
}

namespace hd {

/// Registers the `replay` subcommand on the application.
void addReplayCommand(CLI::App& app);

}  // namespace hd
