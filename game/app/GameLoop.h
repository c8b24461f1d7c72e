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
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/PeerLink.h"
#include "app/PeerReplay.h"
#include "input/InputConfig.h"
#include "render/Camera.h"
#include "render/SceneOverlays.h"
#include "sim/Simulation.h"

struct GLFWwindow;

namespace hd {

struct GameOptions {
    std::filesystem::path dataDir;   ///< holds shaders/ and assets/
    std::string trackName = "default";///< picks assets/models/track_<name>.glb (built in memory if absent)
    int width = 1280;                ///< window or frame size, pixels
    int height = 720;
    bool vsync = true;
    bool fullscreen = false;
    bool hud = true;
    int msaaSamples = -1;            ///< -1 = auto (4x on GPUs, off on llvmpipe)
    float renderScale = 0.0f;        ///< scene resolution share; 0 = auto (window: 0.6 on llvmpipe, headless: 1)
    CameraMode camera = CameraMode::Chase;
    std::vector<std::pair<double, std::filesystem::path>> screenshots;  ///< (simulated time s, PNG path)
    std::optional<std::filesystem::path> video;                          ///< .mp4 / .avi
    double videoFps = 30.0;          ///< frames per simulated second
    double durationS = 0.0;          ///< headless: stop after this many simulated seconds (0 = when `finished` says)
    bool debugDraw = false;          ///< overlay the simulation's DebugDraw lines (F3 toggles in the window)
    InputConfig input;               ///< keys, keyboard steering feel, gamepad dead zones
    int maxFrames = 0;               ///< window: close after this many frames (0 = never; for automated runs)
    /// --peer-replay: another drive's telemetry shown as the peer car, with its lap and gap in the
    /// HUD (null = none; FrameExtras::peer, when set, wins).
    std::shared_ptr<const PeerReplay> peerReplay;
    /// --peer HOST:PORT: the peer of a shared world over the network (PeerLink.h); wins over
    /// peerReplay. Shared: the game loops send the own car and show the peer's through it.
    std::shared_ptr<PeerLink> peerLink;
};

/// Controls for the next tick when nobody is at the keyboard (autopilot, script).
using ControlPlanner = std::function<Controls(const Simulation&)>;
/// Advances the simulation by one tick with the given controls (defaults to Simulation::step; a
/// DriveSession passes its own step so telemetry is written).
using TickFunction = std::function<void(const Controls&)>;
/// True once the drive should end.
using FinishedFunction = std::function<bool()>;
/// What a frame shows besides the car: the tracking views (null = none) and a HUD notice (empty =
/// the game's own), asked for once per rendered frame.
struct FrameExtras {
    std::function<const SceneOverlays*()> overlays;
    std::function<std::string()> message;
    /// The peer car of a shared world (or a ghost) at the simulated time being drawn, s; null = none.
    std::function<PeerDisplay(double timeS)> peer;
};

/// Windowed game. `planner` null = the player drives (keyboard, gamepad if one is connected); set =
/// the planner drives and the player watches (cameras, pause still work). Returns a process exit
/// code; failures (no display, shaders missing) print one line.
int runWindowedGame(const GameOptions& options, Simulation& sim, const ControlPlanner& planner = {},
                    const TickFunction& tick = {}, const FinishedFunction& finished = {}, const FrameExtras& extras = {});

/// Headless drive with rendering. Runs until durationS or `finished`, whichever comes first, writing
/// screenshots and the video. Returns a process exit code.
int runRenderedDrive(const GameOptions& options, Simulation& sim, const ControlPlanner& planner,
                     const TickFunction& tick = {}, const FinishedFunction& finished = {}, const FrameExtras& extras = {});

class GameScene;
class GlfwWindow;
class KeyboardDriver;

/// The scene for a drive on `sim`'s track (the committed .glb, or built from the track data).
std::expected<std::unique_ptr<GameScene>, std::string> makeScene(const GameOptions& options, const Simulation& sim, GLFWwindow* window);

/// The game's window for a drive on `sim`'s track (size, vsync, fullscreen from the options).
std::expected<std::unique_ptr<GlfwWindow>, std::string> openGameWindow(const GameOptions& options, const Simulation& sim);

/// The keyboard's or the gamepad's controls this frame.
struct ManualInput {
    Controls controls;   ///< the pad's while it is moved, else the keyboard's (reverse latch and all)
    bool inUse = false;  ///< a key held, the keyboard's wheel still centring, or the pad moved: another driver must yield
};
/// Polls the keys and the pad and advances the keyboard's steering ramp by `dtS`.
ManualInput manualControls(GlfwWindow& window, KeyboardDriver& keyboard, const InputConfig& input, float dtS, float speedMps);

/// Parses "T:path" (T in simulated seconds, >= 0) for --screenshot. One-line error.
std::expected<std::pair<double, std::filesystem::path>, std::string> parseScreenshotSpec(const std::string& spec);

/// The simulation's autopilot as a planner (needs a track). The returned planner owns its Autopilot.
ControlPlanner autopilotPlanner(const Simulation& sim);

}  // namespace hd
