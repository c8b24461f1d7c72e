#include "gesture/OneEuroFilter.h"

#include <cmath>
#include <numbers>

namespace hd {

float OneEuroFilter::alpha(float cutoffHz, double dtS) {
    // Exponential smoothing equivalent of a first-order low-pass: alpha = 1 / (1 + tau / dt).
    const double tau = 1.0 / (2.0 * std::numbers::pi * static_cast<double>(cutoffHz));
    return static_cast<float>(1.0 / (1.0 + tau / dtS));
}

float OneEuroFilter::filter(float x, double dtS) {
    if (!std::isfinite(x)) return x_;
    if (!primed_) {
        primed_ = true;
        x_ = x;
        dx_ = 0.0f;
        return x_;
    }
    if (!(dtS > 0.0) || !std::isfinite(dtS)) return x_;
    const float rawSpeed = static_cast<float>((x - x_) / dtS);
    dx_ += alpha(settings_.derivativeCutoffHz, dtS) * (rawSpeed - dx_);
    const float cutoff = settings_.minCutoffHz + settings_.beta * std::fabs(dx_);
    x_ += alpha(cutoff, dtS) * (x - x_);
    return x_;
}

}  // namespace hd
