#pragma once
// KeyboardDriver: turns on/off keys into smooth Controls, the way good keyboard racing games do.
//
// A key cannot say "a little left", so the steer value ramps towards full lock while the key is held
// and returns to centre when it is released. Both the ramp rate and the reachable lock shrink with
// speed: at a standstill a tap turns the wheels far, at 120 km/h the same tap only nudges the car.
// Pure logic: the caller polls the device (GLFW) and pushes key states and time in.

#include "sim/Controls.h"

namespace hd {

/// Which driving keys are held this frame (arrows or WASD, Space).
struct DriveKeys {
    bool left = false;      ///< steer left
    bool right = false;     ///< steer right
    bool throttle = false;  ///< accelerate (Up / W)
    bool back = false;      ///< brake, and reverse once stopped (Down / S)
    bool handbrake = false; ///< full brake (Space)
};

/// Tuning of the keyboard steering ramp. Plain data with defaults; loadable from the config.
struct KeyboardSettings {
    float steerRatePerS = 2.8f;        ///< steer units per second towards lock at standstill
    float centreRatePerS = 4.5f;       ///< steer units per second back to centre on release
    float highSpeedMps = 30.0f;        ///< speed at which the ramp and the lock are reduced to ...
    float highSpeedRateScale = 0.45f;  ///< ... this share of the standstill rate
    float highSpeedLock = 0.45f;       ///< ... and this maximum |steer|
    float reverseBelowMps = 0.8f;      ///< "back" selects reverse only below this forward speed, m/s
};

class KeyboardDriver {
public:
    explicit KeyboardDriver(KeyboardSettings settings = {}) : settings_(settings) {}

    /// Advances the ramp by `dtS` seconds (clamped to 0..0.25) with the keys held and the car's
    /// signed forward speed in m/s, and returns the Controls to apply (zone None).
    Controls update(const DriveKeys& keys, float dtS, float speedMps);

    /// Current steer value, -1..1.
    float steer() const { return steer_; }
    /// Centres the wheel and forgets the reverse latch (after a reset to the track).
    void reset() { steer_ = 0.0f; reversing_ = false; }

    /// Largest |steer| reachable at this speed (m/s), between highSpeedLock and 1.
    float lockAt(float speedMps) const;
    /// Ramp rate (steer units per second) at this speed.
    float rateAt(float speedMps) const;

private:
    KeyboardSettings settings_;
    float steer_ = 0.0f;
    bool reversing_ = false;
};

}  // namespace hd
