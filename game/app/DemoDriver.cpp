#include "app/DemoDriver.h"

#include <algorithm>
#include <cmath>

#include "gesture/Calibration.h"

namespace hd {

namespace {

/// The pose a person strikes for each calibration prompt: the wheel at rest or at full lock (the
/// lock they have learned), the pedal hand at their own natural zone heights.
GestureIntent calibrationPose(CalibrationStep step, const GestureSettings& g) {
    GestureIntent p;
    switch (step) {
        case CalibrationStep::FullLeft: p.wheelAngleRad = -g.steering.wheel.fullLeftRad; break;
        case CalibrationStep::FullRight: p.wheelAngleRad = g.steering.wheel.fullRightRad; break;
        case CalibrationStep::Raise: p.zone = PedalZone::Forward, p.depth = 1.0f; break;
        case CalibrationStep::Brake: p.zone = PedalZone::Brake, p.depth = 0.5f; break;
        case CalibrationStep::Lower: p.zone = PedalZone::Reverse; break;
        case CalibrationStep::Rest:
        case CalibrationStep::Neutral:
        case CalibrationStep::OpenHand:
        case CalibrationStep::Fist: break;
    }
    return p;
}

}  // namespace

std::expected<std::unique_ptr<DemoDriver>, std::string> DemoDriver::create(const Simulation& sim, const DemoDriverSettings& s) {
    if (!sim.track()) return std::unexpected(std::string("--input demo: the demo driver needs a circuit, not --track flat"));
    std::unique_ptr<DemoDriver> d(new DemoDriver());
    d->settings_ = s;
    d->pilot_ = std::make_unique<Autopilot>(*sim.track(), sim.settings().car);
    d->mind_ = std::make_unique<DriverIntent>(s.gestures);
    d->command_ = std::make_shared<synth::DriverCommand>();
    d->body_ = synth::BodyLayout{};
    d->hands_ = std::make_unique<synth::DriverHands>(d->body_, s.hands);
    *d->command_ = d->hands_->command();
    synth::SynthConfig config;
    config.width = s.width;
    config.height = s.height;
    config.fps = s.fps;
    config.seed = s.seed;
    config.noiseSigma = s.noiseSigma;
    const double total = s.durationS + s.getReadyS + (s.calibrateFirst ? calibrationDurationS() : 0.0) + 1.0;
    config.frames = static_cast<std::int64_t>(std::ceil(total * s.fps));
    auto command = d->command_;
    auto scenario = synth::Scenario::perform([command](double) { return *command; }, total, d->body_);
    d->person_ = std::make_unique<synth::SyntheticDriver>(config, std::move(scenario));
    if (!d->person_->ok()) return std::unexpected("--input demo: " + d->person_->error());
    return d;
}

void DemoDriver::decide(const CarState& car, const TrackProjection& where, double t) {
    const double dt = lastT_ < 0.0 ? 0.0 : t - lastT_;
    lastT_ = t;
    const double start = settings_.getReadyS + (settings_.calibrateFirst ? calibrationDurationS() : 0.0);
    const CalibrationPrompt* prompt =
        settings_.calibrateFirst && t >= settings_.getReadyS ? calibrationPromptAt(t - settings_.getReadyS) : nullptr;
    calibrating_ = prompt != nullptr;
    if (t < start && !prompt) {
        intended_ = Controls{};
        intent_ = GestureIntent{};
    } else if (calibrating_) {
        intended_ = Controls{};
        intent_ = calibrationPose(prompt->step, settings_.gestures);
    } else {
        intended_ = pilot_->drive(car, where);
        intent_ = mind_->update(intended_, car.speedMps, dt);
    }
    *command_ = hands_->follow(wheelDegrees(intent_), pedalZoneIndex(intent_.zone), intent_.depth, dt);
    command_->leftOpenness = prompt && prompt->step == CalibrationStep::Fist ? 0.0 : 1.0;
}

bool DemoDriver::frame(const Simulation& sim, std::int64_t index, cv::Mat& image, MotionFrame& truth) {
    return frame(sim.car(), sim.trackStatus().projection, index, image, truth);
}

bool DemoDriver::frame(const CarState& car, const TrackProjection& where, std::int64_t index, cv::Mat& image, MotionFrame& truth) {
    decide(car, where, static_cast<double>(index) / settings_.fps);
    return person_->render(index, image, truth);
}

}  // namespace hd
