#include "gesture/SteeringWheel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hd {

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
/// A real wheel turns at most about 1.5 turns each way; beyond that the angle is clamped so a
/// tracking glitch that spins the estimate cannot wind the wheel up without end.
constexpr float kMaxWheelRad = 1.5f * kTwoPi;
}  // namespace

float handAngleRad(BodyPoint hub, BodyPoint hand) { return std::atan2(hand.y - hub.y, hand.x - hub.x); }

float wrapAngleRad(float a) {
    a = std::remainder(a, kTwoPi);  // [-pi, pi]
    return a <= -kPi ? a + kTwoPi : a;
}

float unwrapAngleRad(float previous, float raw) { return previous + wrapAngleRad(raw - previous); }

float wheelToSteer(float angle, const WheelGeometry& wheel, float deadZoneRad) {
    const float mag = std::fabs(angle) - deadZoneRad;
    if (!(mag > 0.0f)) return 0.0f;
    const float full = (angle > 0.0f ? wheel.fullRightRad : wheel.fullLeftRad) - deadZoneRad;
    const float s = full > 0.0f ? std::min(mag / full, 1.0f) : 1.0f;
    return angle > 0.0f ? s : -s;
}

float steerToWheel(float steer, const WheelGeometry& wheel, float deadZoneRad) {
    steer = std::clamp(steer, -1.0f, 1.0f);
    if (steer == 0.0f) return 0.0f;
    const float full = (steer > 0.0f ? wheel.fullRightRad : wheel.fullLeftRad) - deadZoneRad;
    const float mag = deadZoneRad + std::fabs(steer) * full;
    return steer > 0.0f ? mag : -mag;
}

float SteeringWheel::update(BodyPoint hand, double dtS) {
    const WheelGeometry& w = settings_.wheel;
    const float dx = hand.x - w.hub.x, dy = hand.y - w.hub.y;
    const bool nearHub = std::hypot(dx, dy) < settings_.hubHoldShare * w.radius;
    if (!nearHub) {
        const float raw = wrapAngleRad(handAngleRad(w.hub, hand) - w.restAngleRad);
        unwrapped_ = primed_ ? unwrapAngleRad(unwrapped_, raw) : raw;
        unwrapped_ = std::clamp(unwrapped_, -kMaxWheelRad, kMaxWheelRad);
        primed_ = true;
    }
    if (primed_) filter_.filter(unwrapped_, dtS);
    return steer();
}

void SteeringWheel::reset() {
    primed_ = false;
    unwrapped_ = 0.0f;
    filter_.reset();
}

}  // namespace hd
