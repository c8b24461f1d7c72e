#pragma once
// Hud: the driving overlay (Dear ImGui): speed, the four pedal zones with the current one lit, a
// steering-wheel icon turned by the steer input, gear, lap time, best lap, checkpoint progress, FPS,
// and a pause menu. Works in a GLFW window (mouse/keyboard through ImGui's GLFW backend) and headless
// (display size and time pushed in, no input).

#include <expected>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "render/Camera.h"
#include "sim/Controls.h"

struct GLFWwindow;

namespace hd {

struct HudData {
    float speedKmh = 0.0f;            ///< shown rounded, absolute value
    PedalZone zone = PedalZone::Neutral;  ///< lit zone (use displayedZone for keyboard/gamepad input)
    float steer = 0.0f;               ///< -1..1, turns the wheel icon
    int gear = 0;                     ///< -1 = R, 0 = N, 1.. forward
    double lapTimeS = 0.0;            ///< current lap, seconds
    std::optional<double> bestLapS;   ///< best completed lap
    int lap = 1;                      ///< lap number, 1-based
    int checkpoint = 0;               ///< checkpoints passed this lap
    int checkpointCount = 0;          ///< checkpoints per lap (0 hides the bar)
    float fps = 0.0f;                 ///< frames per second, measured by the caller
    bool paused = false;              ///< shows the pause menu
    CameraMode camera = CameraMode::Chase;
    std::string message;              ///< one-line notice (e.g. "no gamepad: keyboard"), empty = none
    std::string peerLine;             ///< the peer car's lap and gap (PeerCar.h peerHudLine), under the lap times; empty = no peer
    std::string debugText;            ///< multi-line debug panel, bottom left (the pipeline's latencies), empty = none
};

enum class HudAction { None, Resume, Reset, Quit };

/// The zone to light for direct throttle/brake input (zone None): reverse, brake, forward or neutral.
PedalZone displayedZone(const Controls& controls);
/// "1:23.456" (minutes:seconds.millis); "--:--.---" for negative or non-finite values.
std::string formatLapTime(double seconds);
/// Frame rows (pixels from the top) the HUD's top-right panel (FPS, camera) covers in a frame of
/// `size` pixels, so that other corner overlays (the picture-in-picture) can sit below it.
float hudTopRightPanelBottomPx(glm::ivec2 size);

class Hud {
public:
    /// `window` null = headless (no input). Needs the GL context current.
    static std::expected<std::unique_ptr<Hud>, std::string> create(GLFWwindow* window);
    ~Hud();
    Hud(const Hud&) = delete;
    Hud& operator=(const Hud&) = delete;

    /// Draws the overlay into the currently bound framebuffer of `size` pixels; dtS feeds ImGui's
    /// clock. Returns what the player clicked in the pause menu.
    HudAction draw(const HudData& data, glm::ivec2 size, float dtS);

private:
    Hud() = default;
    HudAction layout(const HudData& data, glm::ivec2 size, float dtS);
    GLFWwindow* window_ = nullptr;
    bool warmedUp_ = false;
    int lastShape_ = 0;
    void* context_ = nullptr;
};

}  // namespace hd
