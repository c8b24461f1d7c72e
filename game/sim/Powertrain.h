#pragma once
// Powertrain: engine torque curve, torque converter at launch and a 6-speed automatic gearbox, turned
// into a drive force at the front contact patches. Pure (no Bullet), unit-tested.

#include "sim/CarSettings.h"

namespace hd {

struct PowertrainOutput {
    float driveForceN = 0.0f; ///< total force at the driven contact patches, N, + = forwards
    int gear = 1;             ///< -1 reverse, 1.. forward
    float engineRpm = 0.0f;   ///< rev/min
    float rotatingMassKg = 0.0f; ///< wheels and engine as equivalent extra mass in this gear, kg
};

class Powertrain {
public:
    explicit Powertrain(const CarSettings& settings) : s_(&settings) {}

    /// One tick: throttle 0..1, reverse selected, forwardSpeedMps signed (m/s, < 0 rolling backwards), dtS (s).
    PowertrainOutput update(float throttle, bool reverse, float forwardSpeedMps, float dtS);

    /// Back to first gear, no shift in progress (a reset).
    void reset();

    /// Full-load torque at rpm, N m (linear between the curve's points, 0 beyond the last).
    float fullLoadTorque(float rpm) const;
    /// Engine speed that wheel speed speedMps gives in gear (1-based, or -1 for reverse), rev/min.
    float wheelRpm(float speedMps, int gear) const;

private:
    float ratio(int gear) const;

    const CarSettings* s_;
    int gear_ = 1;
    float sinceShiftS_ = 1e3f;
};

}  // namespace hd
