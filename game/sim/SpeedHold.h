#pragma once
// SpeedHold: the Neutral pedal zone's cruise control. The paper's wording is "the car comes to keep its
// speed": on entering Neutral the current speed is captured and a PI controller holds it with the
// throttle and, when the road pulls the car faster, the brake. Pure and unit-tested.

namespace hd {

struct SpeedHoldGains {
    float kp = 0.6f;          ///< throttle per m/s of speed error
    float ki = 0.5f;          ///< throttle per (m/s * s) of accumulated error
    float integralMax = 0.8f; ///< anti-windup: the integral term stays within +-this (throttle units)
    float brakeScale = 0.15f; ///< brake pedal per unit of negative output (the brakes are ~5x stronger than the engine)
};

/// Pedal commands from the controller, both 0..1 and never both non-zero.
struct PedalCommand {
    float throttle = 0.0f;
    float brake = 0.0f;
};

class SpeedHold {
public:
    explicit SpeedHold(SpeedHoldGains gains = {}) : gains_(gains) {}

    /// Starts holding targetMps (the speed on entering Neutral, m/s, >= 0) and clears the integral.
    void engage(float targetMps);
    float target() const { return target_; }

    /// One controller step: speedMps is the current speed magnitude along the direction being held (m/s),
    /// dtS the tick length (s). Returns the pedals to apply this tick.
    PedalCommand update(float speedMps, float dtS);

private:
    SpeedHoldGains gains_;
    float target_ = 0.0f;
    float integral_ = 0.0f;
};

}  // namespace hd
