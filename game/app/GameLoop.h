#pragma once
// The game loops that put the simulation on screen:
//  - runWindowedGame: the keyboard/gamepad game in a GLFW window (vsync, fixed simulation steps,
//    render interpolation, chase/cockpit/orbit cameras, HUD, pause menu).
//  - runRenderedDrive: the same frames headless through EGL, for screenshots at chosen simulated
//    times and a video at a chosen frame rate of simulated time.
// Both take the Simulation from the caller (a DriveSession, a test, the default game) and a planner
// that says what the non-human driver (autopilot, script) wants for the next tick.

#include <expected>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/Camera.h"
#include "sim/Simulation.h"

namespace hd {

struct GameOptions {
    std::filesystem::path dataDir;   ///< holds shaders/ and assets/
    std::string trackName = "default";///< picks assets/models/track_<name>.glb (built in memory if absent)
    int width = 1280;                ///< window or frame size, pixels
    int height = 720;
    bool vsync = true;
    bool fullscreen = false;
    bool hud = true;
    int msaaSamples = 4;
    CameraMode camera = CameraMode::Chase;
    std::vector<std::pair<double, std::filesystem::path>> screenshots;  ///< (simulated time s, PNG path)
    std::optional<std::filesystem::path> video;                          ///< .mp4 / .avi
    double videoFps = 30.0;          ///< frames per simulated second
    double durationS = 0.0;          ///< headless: stop after this many simulated seconds (0 = when `finished` says)
};

/// Controls for the next tick when nobody is at the keyboard (autopilot, script).
using ControlPlanner = std::function<Controls(const Simulation&)>;
/// Advances the simulation by one tick with the given controls (defaults to Simulation::step; a
/// DriveSession passes its own step so telemetry is written).
using TickFunction = std::function<void(const Controls&)>;
/// True once the drive should end.
using FinishedFunction = std::function<bool()>;

/// Windowed game. `planner` null = the player drives (keyboard, gamepad if one is connected); set =
/// the planner drives and the player watches (cameras, pause still work). Returns a process exit
/// code; failures (no display, shaders missing) print one line.
int runWindowedGame(const GameOptions& options, Simulation& sim, const ControlPlanner& planner = {},
                    const TickFunction& tick = {}, const FinishedFunction& finished = {});

/// Headless drive with rendering. Runs until durationS or `finished`, whichever comes first, writing
/// screenshots and the video. Returns a process exit code.
int runRenderedDrive(const GameOptions& options, Simulation& sim, const ControlPlanner& planner,
                     const TickFunction& tick = {}, const FinishedFunction& finished = {});

/// Parses "T:path" (T in simulated seconds, >= 0) for --screenshot. One-line error.
std::expected<std::pair<double, std::filesystem::path>, std::string> parseScreenshotSpec(const std::string& spec);

/// A planner that follows the centre line at a modest speed (pure pursuit). Used where no autopilot
/// is given; needs a track.
ControlPlanner centreLinePlanner(const Track& track, float cruiseMps = 16.0f);

}  // namespace hd
