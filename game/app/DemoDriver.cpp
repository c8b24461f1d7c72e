#include "app/DemoDriver.h"

#include <algorithm>
#include <cmath>

namespace hd {

std::expected<std::unique_ptr<DemoDriver>, std::string> DemoDriver::create(const Simulation& sim, const DemoDriverSettings& s) {
    if (!sim.track()) return std::unexpected(std::string("--input demo: the demo driver needs a circuit, not --track flat"));
    std::unique_ptr<DemoDriver> d(new DemoDriver());
    d->settings_ = s;
    d->pilot_ = std::make_unique<Autopilot>(*sim.track(), sim.settings().car);
    d->lock_ = KeyboardDriver(s.gestures.speedLimit);
    d->command_ = std::make_shared<synth::DriverCommand>();
    d->body_ = synth::BodyLayout{};
    d->pedalY_ = d->command_->pedalHandY;
    synth::SynthConfig config;
    config.width = s.width;
    config.height = s.height;
    config.fps = s.fps;
    config.seed = s.seed;
    config.noiseSigma = s.noiseSigma;
    config.frames = static_cast<std::int64_t>(std::ceil(s.durationS * s.fps)) + 1;
    auto command = d->command_;
    auto scenario = synth::Scenario::perform([command](double) { return *command; }, s.durationS + 1.0, d->body_);
    d->person_ = std::make_unique<synth::SyntheticDriver>(config, std::move(scenario));
    if (!d->person_->ok()) return std::unexpected("--input demo: " + d->person_->error());
    return d;
}

void DemoDriver::decide(const Simulation& sim, double t) {
    const GestureSettings& g = settings_.gestures;
    const CarState& car = sim.car();
    intended_ = pilot_->drive(car, sim.trackStatus().projection);

    // Pedals: the autopilot's continuous throttle/brake become a zone and a depth into it. Near
    // the target speed the person rests in Neutral, which holds the speed (SpeedHold).
    PedalZone want = PedalZone::Neutral;
    if (intended_.brake > 0.15f) want = PedalZone::Brake;
    else if (intended_.throttle > 0.25f || (car.speedMps < 3.0f && intended_.throttle > 0.0f)) want = PedalZone::Forward;
    const double dt = lastT_ < 0.0 ? 0.0 : t - lastT_;
    zoneSinceS_ += dt;
    if (want != zone_ && zoneSinceS_ >= settings_.minZoneHoldS) {
        zone_ = want;
        zoneSinceS_ = 0.0;
    }
    float depth = 0.0f;
    if (zone_ == PedalZone::Forward) depth = (intended_.throttle - g.pedals.minThrottle) / (1.0f - g.pedals.minThrottle);
    if (zone_ == PedalZone::Brake) depth = (intended_.brake - g.pedals.minBrake) / (1.0f - g.pedals.minBrake);
    const float heightFaceR = heightFor(zone_, std::clamp(depth, 0.0f, 1.0f), g.pedals);

    // Wheel: the steer the autopilot wants, divided by the speed-sensitive lock the gesture side
    // will multiply by, turned into hand travel.
    const float lock = std::max(lock_.lockAt(car.speedMps), 1e-3f);
    const float wheelRad = steerToWheel(std::clamp(intended_.steer / lock, -1.0f, 1.0f), g.steering.wheel, g.steering.deadZoneRad);

    // Gesture units (the tracker's face radii below its face centre) to the generator's body
    // units; the wheel angle needs no conversion (the generator's wheel is the default wheel).
    const double faceR = 0.5 * (body_.faceAxes.x + body_.faceAxes.y);
    const double trackedR = faceR * settings_.trackedFaceRadiusScale;
    const double trackedFaceY = body_.faceCentre.y + settings_.trackedFaceOffsetY * faceR;
    const double targetY = trackedFaceY + heightFaceR * trackedR;
    const double targetWheelDeg = static_cast<double>(wheelRad) / static_cast<double>(kDegToRad);

    // Hands follow the intention with a first-order lag, as a person's do.
    const double u = dt > 0.0 ? 1.0 - std::exp(-dt / std::max(settings_.handLagS, 1e-3)) : 1.0;
    wheelDeg_ += (targetWheelDeg - wheelDeg_) * u;
    pedalY_ += (targetY - pedalY_) * u;
    lastT_ = t;
    command_->wheelAngleDeg = wheelDeg_;
    command_->pedalHandY = pedalY_;
}

bool DemoDriver::frame(const Simulation& sim, std::int64_t index, cv::Mat& image, MotionFrame& truth) {
    decide(sim, static_cast<double>(index) / settings_.fps);
    return person_->render(index, image, truth);
}

}  // namespace hd
