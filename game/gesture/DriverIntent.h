#pragma once
// DriverIntent: what a player does with their hands to get some Controls, the inverse of
// GestureControls, done the way a player who has learned the mapping does it: the wheel turned so
// far that the speed-sensitive lock gives the wanted steer, and the left hand put into a pedal zone,
// held there a moment rather than flicked, and clearly inside it. The demo driver performs it
// live; the generator performs recorded drives with it.

#include "gesture/GestureControls.h"
#include "sim/Controls.h"

namespace hd {

/// The hands' pose, in the gesture module's terms.
struct GestureIntent {
    float wheelAngleRad = 0.0f;        ///< + = turning right
    PedalZone zone = PedalZone::Neutral;
    float depth = 0.0f;                ///< 0..1 into Forward or Brake
};

struct DriverIntentSettings {
    double minZoneHoldS = 0.3;  ///< a pedal zone is held at least this long, s
    float brakeOn = 0.15f;      ///< direct controls (zone None): brake above this is the Brake zone
    float throttleOn = 0.25f;   ///< ... throttle above this is Forward (below it Neutral holds the speed)
    float minDepth = 0.25f;     ///< the hand goes at least this deep into Forward or Brake
};

/// The intent's wheel angle in degrees (+ = right), as synth::DriverCommand takes it.
inline double wheelDegrees(const GestureIntent& intent) {
    return static_cast<double>(intent.wheelAngleRad) / static_cast<double>(kDegToRad);
}

/// The zone as the generator numbers it (synth::pedalHandY): 0 Forward, 1 Neutral (and None),
/// 2 Brake, 3 Reverse. Numbers, not the generator's types: the gesture module does not link it.
inline int pedalZoneIndex(PedalZone zone) {
    switch (zone) {
        case PedalZone::Forward: return 0;
        case PedalZone::Brake: return 2;
        case PedalZone::Reverse: return 3;
        case PedalZone::Neutral:
        case PedalZone::None: break;
    }
    return 1;
}

class DriverIntent {
public:
    explicit DriverIntent(const GestureSettings& gestures, DriverIntentSettings settings = {});

    /// The pose for `wanted` controls (any zone, or None with throttle/brake) at the car's signed
    /// speed, `dtS` after the previous call.
    GestureIntent update(const Controls& wanted, float speedMps, double dtS);

private:
    GestureSettings gestures_;
    DriverIntentSettings settings_;
    KeyboardDriver lock_;
    PedalZone zone_ = PedalZone::Neutral;
    double zoneForS_ = 1e9;
};

}  // namespace hd
