#include "render/GlfwWindow.h"

#include <epoxy/gl.h>
// epoxy must come first: it replaces the system GL header GLFW would otherwise include.
#include <GLFW/glfw3.h>

namespace hd {

namespace {
std::string lastGlfwError() {
    const char* desc = nullptr;
    glfwGetError(&desc);
    return desc ? desc : "unknown error";
}
}  // namespace

std::expected<std::unique_ptr<GlfwWindow>, std::string> GlfwWindow::create(const WindowSettings& s) {
    if (!glfwInit()) return std::unexpected("window: GLFW could not start (" + lastGlfwError() + "); use --headless");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // the renderer does its own MSAA in an offscreen buffer
    std::unique_ptr<GlfwWindow> self(new GlfwWindow());
    GLFWmonitor* monitor = s.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    int w = s.width, h = s.height;
    if (monitor) {
        const GLFWvidmode* mode = glfwGetVideoMode(monitor);
        w = mode->width;
        h = mode->height;
    }
    self->window_ = glfwCreateWindow(w, h, s.title.c_str(), monitor, nullptr);
    if (!self->window_) {
        const std::string e = lastGlfwError();
        glfwTerminate();
        return std::unexpected("window: no OpenGL 3.3 core window (" + e + ")");
    }
    self->fullscreen_ = monitor != nullptr;
    self->windowedSize_[0] = s.width;
    self->windowedSize_[1] = s.height;
    self->vsync_ = s.vsync;
    glfwMakeContextCurrent(self->window_);
    glfwSwapInterval(s.vsync ? 1 : 0);
    glfwSetWindowUserPointer(self->window_, self.get());
    glfwSetKeyCallback(self->window_, &GlfwWindow::keyCallback);
    return self;
}

GlfwWindow::~GlfwWindow() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlfwWindow::keyCallback(GLFWwindow* w, int key, int, int action, int) {
    auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
    if (!self || action != GLFW_PRESS) return;
    switch (key) {
        case GLFW_KEY_ESCAPE: self->pressed_.push_back(GameKey::Quit); break;
        case GLFW_KEY_P: self->pressed_.push_back(GameKey::Pause); break;
        case GLFW_KEY_R: self->pressed_.push_back(GameKey::Reset); break;
        case GLFW_KEY_C: self->pressed_.push_back(GameKey::Camera); break;
        case GLFW_KEY_F11: self->pressed_.push_back(GameKey::Fullscreen); break;
        default: break;
    }
}

glm::ivec2 GlfwWindow::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
}

void GlfwWindow::present() { glfwSwapBuffers(window_); }

std::vector<GameKey> GlfwWindow::pollEvents() {
    glfwPollEvents();
    std::vector<GameKey> out;
    out.swap(pressed_);
    return out;
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
double GlfwWindow::timeS() const { return glfwGetTime(); }

void GlfwWindow::toggleFullscreen() {
    if (!fullscreen_) {
        glfwGetWindowPos(window_, &windowedPos_[0], &windowedPos_[1]);
        glfwGetWindowSize(window_, &windowedSize_[0], &windowedSize_[1]);
        GLFWmonitor* m = glfwGetPrimaryMonitor();
        if (!m) return;
        const GLFWvidmode* mode = glfwGetVideoMode(m);
        glfwSetWindowMonitor(window_, m, 0, 0, mode->width, mode->height, mode->refreshRate);
    } else {
        glfwSetWindowMonitor(window_, nullptr, windowedPos_[0], windowedPos_[1], windowedSize_[0], windowedSize_[1], 0);
    }
    fullscreen_ = !fullscreen_;
    glfwSwapInterval(vsync_ ? 1 : 0);
}

DriveKeys GlfwWindow::driveKeys() const {
    auto down = [&](int k) { return glfwGetKey(window_, k) == GLFW_PRESS; };
    DriveKeys k;
    k.left = down(GLFW_KEY_LEFT) || down(GLFW_KEY_A);
    k.right = down(GLFW_KEY_RIGHT) || down(GLFW_KEY_D);
    k.throttle = down(GLFW_KEY_UP) || down(GLFW_KEY_W);
    k.back = down(GLFW_KEY_DOWN) || down(GLFW_KEY_S);
    k.handbrake = down(GLFW_KEY_SPACE);
    return k;
}

std::optional<GamepadReading> GlfwWindow::gamepad() const {
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
        GLFWgamepadstate st;
        if (!glfwJoystickIsGamepad(j) || !glfwGetGamepadState(j, &st)) continue;
        GamepadReading r;
        r.leftX = st.axes[GLFW_GAMEPAD_AXIS_LEFT_X];
        r.leftTrigger = st.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER];
        r.rightTrigger = st.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER];
        r.reverseButton = st.buttons[GLFW_GAMEPAD_BUTTON_B] == GLFW_PRESS;
        r.brakeButton = st.buttons[GLFW_GAMEPAD_BUTTON_A] == GLFW_PRESS;
        return r;
    }
    return std::nullopt;
}

}  // namespace hd
