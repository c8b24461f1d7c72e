#include "platform/GlfwWindow.h"

#include <epoxy/gl.h>
// epoxy must come first: it replaces the system GL header GLFW would otherwise include.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>

namespace hd {

namespace {
int glfwKeyCode(const std::string& n) {
    if (n.size() == 1 && n[0] >= 'A' && n[0] <= 'Z') return GLFW_KEY_A + (n[0] - 'A');
    if (n.size() == 1 && n[0] >= '0' && n[0] <= '9') return GLFW_KEY_0 + (n[0] - '0');
    if (n.size() >= 2 && n[0] == 'F') {
        const int k = std::atoi(n.c_str() + 1);
        if (k >= 1 && k <= 12) return GLFW_KEY_F1 + (k - 1);
    }
    static const std::pair<const char*, int> kTable[] = {
        {"LEFT", GLFW_KEY_LEFT}, {"RIGHT", GLFW_KEY_RIGHT}, {"UP", GLFW_KEY_UP}, {"DOWN", GLFW_KEY_DOWN},
        {"SPACE", GLFW_KEY_SPACE}, {"ESCAPE", GLFW_KEY_ESCAPE}, {"ENTER", GLFW_KEY_ENTER}, {"TAB", GLFW_KEY_TAB},
        {"BACKSPACE", GLFW_KEY_BACKSPACE}, {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT}, {"RIGHT_SHIFT", GLFW_KEY_RIGHT_SHIFT},
        {"LEFT_CONTROL", GLFW_KEY_LEFT_CONTROL}, {"RIGHT_CONTROL", GLFW_KEY_RIGHT_CONTROL}, {"LEFT_ALT", GLFW_KEY_LEFT_ALT},
        {"RIGHT_ALT", GLFW_KEY_RIGHT_ALT}};
    for (const auto& [name, code] : kTable)
        if (n == name) return code;
    return -1;
}
std::vector<int> codesFor(const std::vector<std::string>& names) {
    std::vector<int> out;
    for (const auto& n : names)
        if (const int c = glfwKeyCode(n); c >= 0) out.push_back(c);
    return out;
}
bool contains(const std::vector<int>& v, int k) { return std::find(v.begin(), v.end(), k) != v.end(); }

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
    self->setKeyBindings(KeyBindings{});
    return self;
}

GlfwWindow::~GlfwWindow() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlfwWindow::keyCallback(GLFWwindow* w, int key, int, int action, int) {
    auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
    if (!self || action != GLFW_PRESS) return;
    const Codes& c = self->codes_;
    if (contains(c.quit, key)) self->pressed_.push_back(GameKey::Quit);
    if (contains(c.pause, key)) self->pressed_.push_back(GameKey::Pause);
    if (contains(c.reset, key)) self->pressed_.push_back(GameKey::Reset);
    if (contains(c.camera, key)) self->pressed_.push_back(GameKey::Camera);
    if (contains(c.fullscreen, key)) self->pressed_.push_back(GameKey::Fullscreen);
    if (key == GLFW_KEY_F2) self->pressed_.push_back(GameKey::Calibrate);
    if (key == GLFW_KEY_F3) self->pressed_.push_back(GameKey::DebugDraw);
    if (key == GLFW_KEY_F4) self->pressed_.push_back(GameKey::PictureInPicture);
    if (key == GLFW_KEY_F5) self->pressed_.push_back(GameKey::VirtualPerson);
    if (key == GLFW_KEY_F6) self->pressed_.push_back(GameKey::Latency);
}

void GlfwWindow::setKeyBindings(const KeyBindings& k) {
    codes_ = {codesFor(k.left), codesFor(k.right), codesFor(k.throttle), codesFor(k.back), codesFor(k.brake),
              codesFor(k.reset), codesFor(k.pause), codesFor(k.camera), codesFor(k.fullscreen), codesFor(k.quit)};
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
    auto down = [&](const std::vector<int>& keys) {
        return std::any_of(keys.begin(), keys.end(), [&](int k) { return glfwGetKey(window_, k) == GLFW_PRESS; });
    };
    DriveKeys k;
    k.left = down(codes_.left);
    k.right = down(codes_.right);
    k.throttle = down(codes_.throttle);
    k.back = down(codes_.back);
    k.handbrake = down(codes_.brake);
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
