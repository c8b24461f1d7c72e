#pragma once
// Autopilot: a built-in driver for demos and tests. Pure pursuit on the track's centre line for the
// steering, and a speed profile from curvature (lateral-acceleration limit, then braking distances
// propagated backwards) for throttle and brake. Produces ordinary Controls (zone None).

#include <vector>

#include "sim/CarSettings.h"
#include "sim/CarState.h"
#include "sim/Controls.h"
#include "sim/Track.h"

namespace hd {

struct AutopilotSettings {
    float lateralAccelMps2 = 6.5f;  ///< cornering limit used for the speed profile, m/s^2 (~0.65 g, on a tyre good for 1 g)
    float brakingMps2 = 6.5f;       ///< deceleration planned for braking zones, m/s^2
    float maxSpeedMps = 50.0f;      ///< never faster than this, m/s (180 km/h)
    float lookaheadTimeS = 0.45f;   ///< pure-pursuit look-ahead distance per m/s of speed, s
    float lookaheadMinM = 5.0f;     ///< m
    float lookaheadMaxM = 30.0f;    ///< m
    float speedGain = 0.6f;         ///< throttle per m/s below the target
    float brakeGain = 0.25f;        ///< brake per m/s above the target
};

class Autopilot {
public:
    Autopilot(const Track& track, const CarSettings& car, AutopilotSettings settings = {});

    /// Controls for the next tick, from the car's state and its projection onto the track.
    Controls drive(const CarState& car, const TrackProjection& where) const;

    /// Planned speed at each track sample, m/s (same indexing as Track::samples()).
    const std::vector<float>& speedProfile() const { return profile_; }
    /// Planned speed at arc length s, m/s.
    float targetSpeed(double s) const;

private:
    const Track* track_;
    CarSettings car_;
    AutopilotSettings s_;
    std::vector<float> profile_;
};

}  // namespace hd
