#include "gesture/DriverIntent.h"

#include <algorithm>
#include <cmath>

namespace hd {

DriverIntent::DriverIntent(const GestureSettings& gestures, DriverIntentSettings settings)
    : gestures_(gestures), settings_(settings), lock_(gestures.speedLimit) {}

GestureIntent DriverIntent::update(const Controls& in, float speedMps, double dtS) {
    const Controls wanted = sanitized(in);
    PedalZone want = wanted.zone;
    if (want == PedalZone::None) {
        want = PedalZone::Neutral;
        if (wanted.brake > settings_.brakeOn) want = PedalZone::Brake;
        else if (wanted.reverse && wanted.throttle > 0.0f) want = PedalZone::Reverse;
        else if (wanted.throttle > settings_.throttleOn || (std::fabs(speedMps) < 3.0f && wanted.throttle > 0.0f)) want = PedalZone::Forward;
    }
    zoneForS_ += std::max(0.0, dtS);
    if (want != zone_ && zoneForS_ >= settings_.minZoneHoldS) {
        zone_ = want;
        zoneForS_ = 0.0;
    }
    GestureIntent g;
    g.zone = zone_;
    const PedalZoneSettings& p = gestures_.pedals;
    // The zone's pedal: given, or full when 0 (PedalLogic's convention).
    if (zone_ == PedalZone::Forward) {
        const float t = wanted.throttle > 0.0f ? wanted.throttle : 1.0f;
        g.depth = (t - p.minThrottle) / (1.0f - p.minThrottle);
    } else if (zone_ == PedalZone::Brake) {
        const float b = wanted.brake > 0.0f ? wanted.brake : 1.0f;
        g.depth = (b - p.minBrake) / (1.0f - p.minBrake);
    }
    if (zone_ == PedalZone::Forward || zone_ == PedalZone::Brake) g.depth = std::clamp(g.depth, settings_.minDepth, 1.0f);
    const float lock = std::max(lock_.lockAt(speedMps), 1e-3f);
    g.wheelAngleRad = steerToWheel(std::clamp(wanted.steer / lock, -1.0f, 1.0f), gestures_.steering.wheel, gestures_.steering.deadZoneRad);
    return g;
}

}  // namespace hd
