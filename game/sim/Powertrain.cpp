#include "sim/Powertrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hd {

namespace {
constexpr float kRadPerSToRpm = 60.0f / (2.0f * std::numbers::pi_v<float>);
}

void Powertrain::reset() {
    gear_ = 1;
    sinceShiftS_ = 1e3f;
}

float Powertrain::ratio(int gear) const {
    if (gear < 0) return s_->reverseRatio * s_->finalDrive;
    const auto n = static_cast<int>(s_->gearRatios.size());
    return s_->gearRatios[static_cast<std::size_t>(std::clamp(gear, 1, n) - 1)] * s_->finalDrive;
}

float Powertrain::wheelRpm(float speedMps, int gear) const {
    return std::abs(speedMps) / s_->wheelRadiusM * kRadPerSToRpm * ratio(gear);
}

float Powertrain::fullLoadTorque(float rpm) const {
    const auto& c = s_->torqueCurve;
    if (c.empty() || rpm >= c.back().rpm) return 0.0f;
    if (rpm <= c.front().rpm) return c.front().torqueNm;
    for (std::size_t i = 1; i < c.size(); ++i) {
        if (rpm <= c[i].rpm) {
            const float f = (rpm - c[i - 1].rpm) / (c[i].rpm - c[i - 1].rpm);
            return c[i - 1].torqueNm + (c[i].torqueNm - c[i - 1].torqueNm) * f;
        }
    }
    return 0.0f;
}

PowertrainOutput Powertrain::update(float throttle, bool reverse, float v, float dtS) {
    sinceShiftS_ += dtS;
    const auto gears = static_cast<int>(s_->gearRatios.size());
    PowertrainOutput out;

    if (reverse) {
        gear_ = -1;
    } else {
        if (gear_ < 1) {
            gear_ = 1;
            sinceShiftS_ = 1e3f;
        }
        // Shift points move with the throttle, as in a real automatic: short-shift when cruising, rev out
        // when flat out. Downshifts only where the lower gear would not immediately want to upshift again.
        const float up = s_->upshiftRpmLight + (s_->upshiftRpmFull - s_->upshiftRpmLight) * throttle;
        const float down = s_->downshiftRpmLight + (s_->downshiftRpmFull - s_->downshiftRpmLight) * throttle;
        const float rpm = wheelRpm(v, gear_);
        if (sinceShiftS_ >= s_->minShiftIntervalS) {
            if (gear_ < gears && rpm > up) {
                ++gear_;
                sinceShiftS_ = 0.0f;
            } else if (gear_ > 1 && rpm < down && wheelRpm(v, gear_ - 1) < up * 0.9f) {
                --gear_;
                sinceShiftS_ = 0.0f;
            }
        }
        if (std::abs(v) < 0.5f) gear_ = 1;  // standing still: the box drops to first
    }
    out.gear = gear_;

    const float wheel = wheelRpm(v, gear_);
    // Torque converter: below its stall speed the engine revs up to it and the converter slips, so
    // the car pulls from rest with the engine near its torque plateau instead of stalling at 0 rpm.
    const float slipRpm = s_->idleRpm + (s_->launchRpm - s_->idleRpm) * throttle;
    out.engineRpm = std::max(wheel, slipRpm);

    // Moving the wrong way for the selected direction: the gearbox would not engage; the pedal logic
    // brakes first (see PedalZone handling in Car).
    const bool wrongWay = reverse ? v > 0.5f : v < -0.5f;
    float torque = 0.0f;
    if (!wrongWay && sinceShiftS_ >= s_->shiftTimeS) {
        if (out.engineRpm < s_->redlineRpm) torque = throttle * fullLoadTorque(out.engineRpm);
        // Closed throttle above idle: pumping losses drag the car (engine braking).
        if (throttle < 0.05f && wheel > s_->idleRpm * 1.2f) torque -= s_->engineBrakeNm;
    }
    float force = torque * ratio(gear_) * s_->drivetrainEfficiency / s_->wheelRadiusM;
    if (reverse) {
        // Reverse speed governor: the drive fades out over the last 1 km/h below the cap, so the car
        // settles just under the cap and never exceeds it on the flat.
        const float band = 1.0f / 3.6f;
        const float fade = std::clamp((s_->reverseSpeedCapMps - std::max(-v, 0.0f)) / band, 0.0f, 1.0f);
        force = -std::max(force, 0.0f) * fade;
    }
    out.driveForceN = force;
    // Accelerating the car also spins up the wheels and, through the gearbox, the engine: an equivalent
    // mass (4 I_wheel + I_engine G^2) / r^2 with G the overall ratio, ~280 kg in first, ~60 kg in sixth.
    const float g = ratio(gear_);
    const float r = s_->wheelRadiusM;
    out.rotatingMassKg = (4.0f * s_->wheelInertiaKgM2 + s_->engineInertiaKgM2 * g * g) / (r * r);
    return out;
}

}  // namespace hd
