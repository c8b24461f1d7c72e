#pragma once
// PedalLogic: turns Controls (throttle/brake/reverse, or one of the paper's pedal zones) into the
// pedals the car actually applies. Pure, stateful only for the Neutral zone's speed hold.
//
//   None    : throttle, brake and reverse as given.
//   Forward : accelerate (the given throttle, or full throttle if it is 0). Rolling backwards, it
//             brakes to a stop first, as a driver would before selecting drive.
//   Neutral : hold the speed captured on entering the zone (SpeedHold, throttle and brake).
//   Brake   : brake (the given brake, or full brake if it is 0) to a stop, and stay stopped.
//   Reverse : stop first if rolling forwards, then reverse gear at the given throttle (or full),
//             speed capped by the powertrain (CarSettings::reverseSpeedCapMps).

#include "sim/Controls.h"
#include "sim/SpeedHold.h"

namespace hd {

struct AppliedPedals {
    float throttle = 0.0f; ///< 0..1
    float brake = 0.0f;    ///< 0..1
    bool reverse = false;  ///< reverse gear selected
};

class PedalLogic {
public:
    /// controls must be sanitized; forwardSpeedMps signed (m/s), dtS the tick (s).
    AppliedPedals update(const Controls& controls, float forwardSpeedMps, float dtS);
    void reset();
    const SpeedHold& speedHold() const { return hold_; }

private:
    SpeedHold hold_;
    PedalZone lastZone_ = PedalZone::None;
    bool holdReverse_ = false;
};

}  // namespace hd
