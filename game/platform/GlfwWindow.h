#pragma once
// GlfwWindow: the platform layer's desktop window with an OpenGL 3.3 core context (GLFW 3.3), plus the
// device polling that feeds the pure input logic in game/input: keyboard keys -> DriveKeys, gamepad ->
// GamepadReading. The renderer sees it only as a GlContext; it lives here, not in game/render, so that
// handdrive_render needs neither game/input nor GLFW's window and input API.
// GLFW 3.3 has no headless platform: without a display, create() fails with one line and the caller
// falls back to EglContext.

#include <expected>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/GamepadMapping.h"
#include "input/InputConfig.h"
#include "input/KeyboardDriver.h"
#include "render/GlContext.h"

struct GLFWwindow;

namespace hd {

struct WindowSettings {
    int width = 1280;          ///< initial client size, pixels
    int height = 720;
    std::string title = "HandDrive";
    bool vsync = true;         ///< swap interval 1
    bool fullscreen = false;   ///< start on the primary monitor
};

/// One-shot key presses the game reacts to (edge-triggered, collected between polls).
/// F2 calibration, F3 debug lines, F4 camera picture-in-picture, F5 virtual person, F6 pipeline
/// latency overlay.
enum class GameKey { Quit, Pause, Reset, Camera, Fullscreen, DebugDraw, PictureInPicture, VirtualPerson, Latency, Calibrate };

class GlfwWindow final : public GlContext {
public:
    static std::expected<std::unique_ptr<GlfwWindow>, std::string> create(const WindowSettings& settings);
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    glm::ivec2 framebufferSize() const override;
    std::uint32_t targetFramebuffer() const override { return 0; }
    void present() override;
    bool isHeadless() const override { return false; }

    /// Processes window events; returns the edge-triggered game keys pressed since the last call.
    std::vector<GameKey> pollEvents();
    bool shouldClose() const;
    void requestClose();
    void toggleFullscreen();
    /// Driving keys held now (default: arrows and WASD, Space).
    DriveKeys driveKeys() const;
    /// Replaces the key bindings (names validated by parseInputConfig; unknown names are ignored).
    void setKeyBindings(const KeyBindings& keys);
    /// The first connected gamepad with a standard mapping, if any.
    std::optional<GamepadReading> gamepad() const;
    /// Seconds since GLFW started (monotonic), for the frame clock of the game loop.
    double timeS() const;
    GLFWwindow* handle() const { return window_; }

private:
    GlfwWindow() = default;
    GLFWwindow* window_ = nullptr;
    std::vector<GameKey> pressed_;
    bool fullscreen_ = false;
    int windowedPos_[2] = {100, 100};
    int windowedSize_[2] = {1280, 720};
    bool vsync_ = true;
    struct Codes {
        std::vector<int> left, right, throttle, back, brake, reset, pause, camera, fullscreen, quit;
    } codes_;
    static void keyCallback(GLFWwindow* w, int key, int scancode, int action, int mods);
};

}  // namespace hd
