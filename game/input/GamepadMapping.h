#pragma once
// GamepadMapping: GLFW-style gamepad axes and buttons -> Controls. Pure logic; GLFW polling lives in
// game/platform/GlfwWindow.cpp and fills GamepadReading.

#include "sim/Controls.h"

namespace hd {

/// One poll of a standard-layout gamepad (GLFW's gamepad mapping).
struct GamepadReading {
    float leftX = 0.0f;          ///< left stick horizontal, -1 = left .. 1 = right
    float leftTrigger = -1.0f;   ///< brake trigger, -1 = released .. 1 = fully pressed (GLFW range)
    float rightTrigger = -1.0f;  ///< throttle trigger, same range
    bool reverseButton = false;  ///< held to select reverse (B / circle)
    bool brakeButton = false;    ///< full brake (A / cross)
};

struct GamepadSettings {
    float stickDeadZone = 0.12f;    ///< |leftX| below this is centre, 0..1
    float triggerDeadZone = 0.05f;  ///< trigger travel below this (0..1 after remap) is ignored
    float steerExponent = 1.5f;     ///< >1 gives finer control near centre
};

/// Removes the dead zone around 0 and rescales so the output still reaches +-1 continuously.
/// NaN reads as 0. `deadZone` is clamped to 0..0.95.
float applyDeadZone(float value, float deadZone);

/// Maps one reading to Controls (zone None).
Controls mapGamepad(const GamepadReading& reading, const GamepadSettings& settings = {});

}  // namespace hd
