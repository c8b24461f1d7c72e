#include "sim/SpeedHold.h"

#include <algorithm>

namespace hd {

void SpeedHold::engage(float targetMps) {
    target_ = std::max(targetMps, 0.0f);
    integral_ = 0.0f;
}

PedalCommand SpeedHold::update(float speedMps, float dtS) {
    const float error = target_ - speedMps;
    // Holding a stop is the brake's job alone; an integral would only fight the brake hold.
    if (target_ < 0.3f) {
        integral_ = 0.0f;
        return {0.0f, 1.0f};
    }
    integral_ = std::clamp(integral_ + gains_.ki * error * dtS, -gains_.integralMax, gains_.integralMax);
    const float u = gains_.kp * error + integral_;
    PedalCommand cmd;
    if (u >= 0.0f) cmd.throttle = std::min(u, 1.0f);
    else cmd.brake = std::min(-u * gains_.brakeScale, 1.0f);
    return cmd;
}

}  // namespace hd
