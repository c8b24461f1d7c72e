#pragma once
// `handdrive view MODEL [--screenshot out.png]`: any glTF 2.0 file under the sun with an orbit camera,
// in a window (drag to orbit, scroll to zoom, Esc to quit) or headless with a screenshot.

namespace CLI {
class App;
}

namespace hd {
/// Registers the `view` subcommand on `app`.
void addViewCommand(CLI::App& app);
}  // namespace hd
