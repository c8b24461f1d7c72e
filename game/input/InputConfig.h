#pragma once
// InputConfig: keyboard bindings and steering feel, gamepad dead zones, loaded from a JSON file
// (`handdrive play --controls FILE`; the defaults are in assets/config/controls.json). Pure: key
// names are validated here and turned into GLFW key codes by GlfwWindow.
//
// {
//   "keyboard": {"steer_rate": 2.8, "centre_rate": 4.5, "high_speed_kmh": 108, "high_speed_rate_scale": 0.45,
//                "high_speed_lock": 0.45,
//                "keys": {"left": ["LEFT", "A"], "right": ["RIGHT", "D"], "throttle": ["UP", "W"], "back": ["DOWN", "S"],
//                         "brake": ["SPACE"], "reset": ["R"], "pause": ["P"], "camera": ["C"], "fullscreen": ["F11"],
//                         "quit": ["ESCAPE"]}},
//   "gamepad": {"stick_dead_zone": 0.12, "trigger_dead_zone": 0.05, "steer_exponent": 1.5},
//   "hand_buttons": {"right_fist": "none", "right_open": "none", "left_fist": "camera", "left_open": "none"},
//   "gestures": {"full_lock_deg": 120, "dead_zone_deg": 2, "zone_hysteresis": 0.16}
// }
// Every field is optional; unknown fields and unknown key names are errors.

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "input/GamepadMapping.h"
#include "input/HandButtonBindings.h"
#include "input/KeyboardDriver.h"

namespace hd {

struct KeyBindings {
    std::vector<std::string> left{"LEFT", "A"};
    std::vector<std::string> right{"RIGHT", "D"};
    std::vector<std::string> throttle{"UP", "W"};
    std::vector<std::string> back{"DOWN", "S"};
    std::vector<std::string> brake{"SPACE"};
    std::vector<std::string> reset{"R"};
    std::vector<std::string> pause{"P"};
    std::vector<std::string> camera{"C"};
    std::vector<std::string> fullscreen{"F11"};
    std::vector<std::string> quit{"ESCAPE"};
};

/// The few gesture settings a player may want to change; the rest comes from calibration.
struct GestureConfig {
    float fullLockDeg = 120.0f;      ///< hand travel around the wheel for full lock, degrees (each side)
    float deadZoneDeg = 2.0f;        ///< wheel angles this small steer straight, degrees
    float zoneHysteresis = 0.16f;    ///< pedal-zone hysteresis band, face radii
};

struct InputConfig {
    KeyboardSettings keyboard;
    KeyBindings keys;
    GamepadSettings gamepad;
    HandButtonBindings handButtons;
    GestureConfig gestures;
};

/// Key names accepted in bindings: A..Z, 0..9, F1..F12, LEFT, RIGHT, UP, DOWN, SPACE, ESCAPE, ENTER,
/// TAB, BACKSPACE, LEFT_SHIFT, RIGHT_SHIFT, LEFT_CONTROL, RIGHT_CONTROL, LEFT_ALT, RIGHT_ALT.
bool isKnownKeyName(std::string_view name);

std::expected<InputConfig, std::string> parseInputConfig(std::string_view json, std::string_view source);
std::expected<InputConfig, std::string> loadInputConfig(const std::filesystem::path& file);

}  // namespace hd
