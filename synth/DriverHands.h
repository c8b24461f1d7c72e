#pragma once
// DriverHands: how a performing person's hands follow what they mean to do. A person does not jump
// to a pose: the hands follow the intention with a first-order lag and turn the wheel no faster than
// a comfortable rate. Shared by everything that makes the generator perform a drive (the game's demo
// driver, live; `handdrive-synth --perform`, from a recorded drive), so both move the same way.

#include "synth/BodyModel.h"
#include "synth/Scenario.h"

namespace hd::synth {

struct DriverHandsSettings {
    double handLagS = 0.08;  ///< the hands follow the intention with this time constant, s
    /// ... and turn the wheel at most this fast, deg/s. (A brisk real turn reaches 400 deg/s; the
    /// tracker loses the hand at the bottom of the wheel above about 200: see gesture/Calibration.h.)
    double maxWheelRateDegS = 180.0;
};

class DriverHands {
public:
    /// Hands of a person with `body`'s proportions, starting at rest (wheel straight, Neutral).
    explicit DriverHands(const BodyLayout& body = {}, DriverHandsSettings settings = {});

    /// The command for the hands `dtS` s after the previous call, heading for the wheel at
    /// `wheelAngleDeg` (+ = right) and the pedal hand in zone `zone` (pedalHandY's numbering: 0
    /// forward, 1 neutral, 2 brake, 3 reverse) at `depth` 0..1. dtS <= 0 (the first call) puts the
    /// hands there at once. Openness keeps the DriverCommand defaults (gripping fist, open left).
    DriverCommand follow(double wheelAngleDeg, int zone, double depth, double dtS);

    /// The last command.
    const DriverCommand& command() const { return command_; }

private:
    BodyLayout body_;
    DriverHandsSettings settings_;
    DriverCommand command_;
};

}  // namespace hd::synth
