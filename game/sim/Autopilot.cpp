#include "sim/Autopilot.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace hd {

Autopilot::Autopilot(const Track& track, const CarSettings& car, AutopilotSettings settings)
    : track_(&track), car_(car), s_(settings) {
    const auto& smp = track.samples();
    const std::size_t n = smp.size();
    const double ds = track.sampleSpacing();
    // Curvature from three samples is noisy; plan on the tightest value within +-6 m.
    const auto window = static_cast<std::size_t>(std::ceil(6.0 / ds));
    profile_.assign(n, s_.maxSpeedMps);
    for (std::size_t i = 0; i < n; ++i) {
        float k = 0.0f;
        for (std::size_t j = 0; j <= 2 * window; ++j) k = std::max(k, std::abs(smp[(i + n + j - window) % n].curvature));
        // v^2 * kappa <= a_lat
        if (k > 1e-6f) profile_[i] = std::min(profile_[i], std::sqrt(s_.lateralAccelMps2 / k));
    }
    // Braking zones: going backwards from every slow point, v_i^2 <= v_{i+1}^2 + 2 a ds. Two passes round
    // the closed lap settle every zone, including the one across the start/finish line.
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = n - 1 - k;
            const float next = profile_[(i + 1) % n];
            profile_[i] = std::min(profile_[i], std::sqrt(next * next + 2.0f * s_.brakingMps2 * static_cast<float>(ds)));
        }
    }
}

float Autopilot::targetSpeed(double s) const {
    const std::size_t n = profile_.size();
    double w = std::fmod(s, track_->length());
    if (w < 0) w += track_->length();
    const auto i = static_cast<std::size_t>(w / track_->sampleSpacing()) % n;
    return profile_[i];
}

Controls Autopilot::drive(const CarState& car, const TrackProjection& where) const {
    Controls c;
    const glm::vec3 fwd = car.orientation * glm::vec3(0, 0, 1);
    const glm::vec3 left = car.orientation * glm::vec3(1, 0, 0);
    const float v = car.speedMps;

    // Pure pursuit from the rear axle: the arc through the rear axle, tangent to the heading, that hits a
    // look-ahead point on the centre line has curvature 2 sin(alpha) / l_d; the single-track steer angle
    // for it is atan(L * curvature).
    const float b = car_.wheelbaseM * car_.frontWeightFraction;  // centre of mass to rear axle
    const glm::vec3 rear = car.position - fwd * b;
    const float ld = std::clamp(s_.lookaheadTimeS * std::max(v, 0.0f), s_.lookaheadMinM, s_.lookaheadMaxM);
    const glm::vec3 target = track_->sampleAt(where.s + ld).position;
    const glm::vec3 d = target - rear;
    const float x = glm::dot(d, left);
    const float z = glm::dot(d, fwd);
    const float dist = std::max(std::sqrt(x * x + z * z), 1.0f);
    const float alpha = std::atan2(x, z);
    const float delta = std::atan(car_.wheelbaseM * 2.0f * std::sin(alpha) / dist);  // + = left
    c.steer = std::clamp(-delta / car_.steerLockRad, -1.0f, 1.0f);

    // Speed: aim at the planned speed a little ahead (the car needs a moment to respond).
    const float vt = std::min(targetSpeed(where.s + std::max(v, 0.0f) * 0.3f), targetSpeed(where.s));
    const float e = vt - v;
    if (e >= 0.0f) c.throttle = std::clamp(s_.speedGain * e, 0.0f, 1.0f);
    else c.brake = std::clamp(-s_.brakeGain * e, 0.0f, 1.0f);
    return c;
}

}  // namespace hd
