#include "input/KeyboardDriver.h"

#include <algorithm>
#include <cmath>

namespace hd {

namespace {
// 0 at standstill, 1 at and above the "high speed"; smoothstep so the feel has no kink.
float speedBlend(float speedMps, float highSpeedMps) {
    if (!(highSpeedMps > 0.0f)) return 0.0f;
    const float t = std::clamp(std::fabs(speedMps) / highSpeedMps, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}
}  // namespace

float KeyboardDriver::lockAt(float speedMps) const {
    const float b = speedBlend(speedMps, settings_.highSpeedMps);
    return 1.0f + (settings_.highSpeedLock - 1.0f) * b;
}

float KeyboardDriver::rateAt(float speedMps) const {
    const float b = speedBlend(speedMps, settings_.highSpeedMps);
    return settings_.steerRatePerS * (1.0f + (settings_.highSpeedRateScale - 1.0f) * b);
}

Controls KeyboardDriver::update(const DriveKeys& keys, float dtS, float speedMps) {
    if (!std::isfinite(dtS)) dtS = 0.0f;
    if (!std::isfinite(speedMps)) speedMps = 0.0f;
    dtS = std::clamp(dtS, 0.0f, 0.25f);

    // Controls::steer: -1 = full left, +1 = full right.
    const int dir = (keys.right ? 1 : 0) - (keys.left ? 1 : 0);
    const float lock = lockAt(speedMps);
    if (dir != 0) {
        // Steering against the current side first snaps through centre at the faster return rate,
        // so a quick left-right correction does not feel sluggish.
        const bool against = steer_ * static_cast<float>(dir) < 0.0f;
        const float rate = against ? settings_.centreRatePerS : rateAt(speedMps);
        steer_ += static_cast<float>(dir) * rate * dtS;
        steer_ = std::clamp(steer_, -lock, lock);
    } else {
        const float step = settings_.centreRatePerS * dtS;
        steer_ = std::fabs(steer_) <= step ? 0.0f : steer_ - std::copysign(step, steer_);
    }
    // If the car sped up while a key was held, the lock shrank: follow it down gently.
    steer_ = std::clamp(steer_, -lock, lock);

    Controls c;
    c.steer = steer_;
    c.zone = PedalZone::None;
    if (keys.throttle) reversing_ = false;
    if (keys.back && !keys.throttle && speedMps < settings_.reverseBelowMps) reversing_ = true;
    if (!keys.back && !keys.throttle && speedMps > settings_.reverseBelowMps) reversing_ = false;
    if (reversing_) {
        c.reverse = true;
        c.throttle = keys.back ? 1.0f : 0.0f;
        c.brake = keys.throttle ? 1.0f : 0.0f;
    } else {
        c.throttle = keys.throttle ? 1.0f : 0.0f;
        c.brake = keys.back ? 1.0f : 0.0f;
    }
    if (keys.handbrake) {
        c.brake = 1.0f;
        c.throttle = 0.0f;
    }
    return c;
}

}  // namespace hd
