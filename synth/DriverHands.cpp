#include "synth/DriverHands.h"

#include <algorithm>
#include <cmath>

namespace hd::synth {

DriverHands::DriverHands(const BodyLayout& body, DriverHandsSettings settings) : body_(body), settings_(settings) {
    command_.pedalHandY = pedalHandY(body_, 1, 0.0);
}

DriverCommand DriverHands::follow(double wheelAngleDeg, int zone, double depth, double dtS) {
    const double dt = std::max(0.0, dtS);
    const double targetY = pedalHandY(body_, zone, depth);
    // A first-order lag, as a person's hands have, and the wheel rate limited on top of it.
    const double u = dt > 0.0 ? 1.0 - std::exp(-dt / std::max(settings_.handLagS, 1e-3)) : 1.0;
    const double maxStep = settings_.maxWheelRateDegS * dt;
    command_.wheelAngleDeg += std::clamp((wheelAngleDeg - command_.wheelAngleDeg) * u, -maxStep, maxStep);
    if (dt == 0.0) command_.wheelAngleDeg = wheelAngleDeg;
    command_.pedalHandY += (targetY - command_.pedalHandY) * u;
    return command_;
}

}  // namespace hd::synth
