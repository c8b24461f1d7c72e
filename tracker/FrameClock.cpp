#include "tracker/FrameClock.h"

#include <algorithm>
#include <cmath>

namespace hd {

int FrameClock::advance(double timeS) {
    int step = 1;
    if (hasLast_ && std::isfinite(timeS) && timeS > lastS_) {
        // Rounded: timestamps k / 30 differ by 1/30 only to within a rounding error.
        const double frames = std::round((timeS - lastS_) * rateHz_);
        step = static_cast<int>(std::clamp(frames, 1.0, static_cast<double>(kMaxStep)));
    }
    if (std::isfinite(timeS)) {
        lastS_ = timeS;
        hasLast_ = true;
    }
    now_ += step;
    step_ = step;
    return step;
}

bool FrameClock::reached(std::int64_t period) const {
    const std::int64_t p = std::max<std::int64_t>(1, period);
    return now_ / p != (now_ - step_) / p;
}

void FrameClock::reset() { *this = FrameClock(rateHz_); }

}  // namespace hd
