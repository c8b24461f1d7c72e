#include "input/GamepadMapping.h"

#include <algorithm>
#include <cmath>

namespace hd {

float applyDeadZone(float value, float deadZone) {
    if (!std::isfinite(value)) return 0.0f;
    deadZone = std::clamp(std::isfinite(deadZone) ? deadZone : 0.0f, 0.0f, 0.95f);
    value = std::clamp(value, -1.0f, 1.0f);
    const float mag = std::fabs(value);
    if (mag <= deadZone) return 0.0f;
    return std::copysign((mag - deadZone) / (1.0f - deadZone), value);
}

Controls mapGamepad(const GamepadReading& r, const GamepadSettings& s) {
    Controls c;
    const float x = applyDeadZone(r.leftX, s.stickDeadZone);
    const float e = std::max(1.0f, std::isfinite(s.steerExponent) ? s.steerExponent : 1.0f);
    c.steer = std::copysign(std::pow(std::fabs(x), e), x);
    // GLFW reports triggers in -1..1; remap to 0..1 travel first.
    auto travel = [&](float t) {
        if (!std::isfinite(t)) return 0.0f;
        return applyDeadZone(std::clamp((t + 1.0f) * 0.5f, 0.0f, 1.0f), s.triggerDeadZone);
    };
    c.throttle = travel(r.rightTrigger);
    c.brake = travel(r.leftTrigger);
    c.reverse = r.reverseButton;
    if (r.brakeButton) {
        c.brake = 1.0f;
        c.throttle = 0.0f;
    }
    return sanitized(c);
}

}  // namespace hd
