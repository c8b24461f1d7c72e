#include "sim/PedalLogic.h"

#include <cmath>

namespace hd {

namespace {
// Below this speed the car counts as stopped for direction changes, m/s (~1 km/h).
constexpr float kStoppedMps = 0.3f;
}

void PedalLogic::reset() {
    hold_ = SpeedHold{};
    lastZone_ = PedalZone::None;
    holdReverse_ = false;
}

AppliedPedals PedalLogic::update(const Controls& c, float v, float dtS) {
    AppliedPedals out;
    const bool entered = c.zone != lastZone_;
    lastZone_ = c.zone;
    switch (c.zone) {
        case PedalZone::None:
            out.throttle = c.throttle;
            out.brake = c.brake;
            out.reverse = c.reverse;
            break;
        case PedalZone::Forward:
            if (v < -kStoppedMps) {
                out.brake = 1.0f;
            } else {
                out.throttle = c.throttle > 0.0f ? c.throttle : 1.0f;
            }
            break;
        case PedalZone::Neutral: {
            if (entered) {
                holdReverse_ = v < -kStoppedMps;
                hold_.engage(std::abs(v) < kStoppedMps ? 0.0f : std::abs(v));
            }
            const float along = holdReverse_ ? -v : v;
            const PedalCommand cmd = hold_.update(along, dtS);
            out.throttle = cmd.throttle;
            out.brake = cmd.brake;
            out.reverse = holdReverse_;
            break;
        }
        case PedalZone::Brake:
            out.brake = c.brake > 0.0f ? c.brake : 1.0f;
            break;
        case PedalZone::Reverse:
            if (v > kStoppedMps) {
                out.brake = 1.0f;
            } else {
                out.reverse = true;
                out.throttle = c.throttle > 0.0f ? c.throttle : 1.0f;
            }
            break;
    }
    return out;
}

}  // namespace hd
