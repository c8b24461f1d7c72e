#pragma once
// DemoDriver: a synthetic person who drives the car with their hands, for `--input demo`, the
// headless main job and the end-to-end tests. The person "looks at the road" (the autopilot reads
// the car's state), decides what to do, and shows it the only way a HandDrive player can: by
// turning an invisible wheel and moving the left hand through the pedal zones (DriverIntent),
// rendered by the project's generator (synth/). The car is driven by what the tracker and
// the gesture module make of those frames, never by the autopilot directly.
//
// The person can first perform the guided calibration (Calibration.h) in their own natural poses,
// as a new player would, and then drive. Their hands follow their intention with a human lag.

#include <cstdint>
#include <expected>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "gesture/DriverIntent.h"
#include "sim/Autopilot.h"
#include "sim/Simulation.h"
#include "synth/DriverHands.h"
#include "synth/Scenario.h"
#include "synth/SyntheticDriver.h"
#include "tracker/MotionFrame.h"

namespace hd {

struct DemoDriverSettings {
    int width = 640;             ///< frame size, pixels
    int height = 480;
    double fps = 30.0;           ///< frames per second of simulated time
    std::uint64_t seed = 1;      ///< clothing, noise
    double noiseSigma = 2.0;     ///< sensor noise, grey levels
    double durationS = 3600.0;   ///< longest drive the clip can hold, s
    /// How the hands follow the intention (lag, wheel rate), the same for `handdrive-synth --perform`.
    synth::DriverHandsSettings hands;
    bool calibrateFirst = false; ///< perform the calibration sequence before driving
    /// Before driving, the person sits at rest this long (hands on the wheel and at Neutral), as a
    /// player does before starting: the tracker acquires the hands in their rest pose. (Acquired
    /// with the pedal hand already raised, the tracker can settle on the wrist end of the forearm
    /// and stay there: issue 9.)
    double getReadyS = 1.0;
    GestureSettings gestures;    ///< the mapping the person has learned (the defaults)
};

class DemoDriver {
public:
    static std::expected<std::unique_ptr<DemoDriver>, std::string> create(const Simulation& sim, const DemoDriverSettings& settings);

    /// The person looks at the car as it is now and shows frame `index` (taken at index / fps):
    /// the image (8-bit BGR) and the generator's ground truth.
    bool frame(const Simulation& sim, std::int64_t index, cv::Mat& image, MotionFrame& truth);
    /// The same from a copy of the car's state (the live pipeline's threads never touch a running
    /// Simulation).
    bool frame(const CarState& car, const TrackProjection& where, std::int64_t index, cv::Mat& image, MotionFrame& truth);

    /// What the person wanted in the last frame (the autopilot's controls; zero while calibrating).
    const Controls& intended() const { return intended_; }
    /// The pedal zone the person is showing (what the gestures should read).
    PedalZone intendedZone() const { return intent_.zone; }
    /// The wheel angle the person is holding, rad (+ = right).
    float intendedWheelRad() const { return intent_.wheelAngleRad; }
    /// True while the calibration sequence is being performed.
    bool calibrating() const { return calibrating_; }
    const synth::DriverCommand& command() const { return *command_; }
    const DemoDriverSettings& settings() const { return settings_; }

private:
    DemoDriver() = default;
    void decide(const CarState& car, const TrackProjection& where, double t);

    DemoDriverSettings settings_;
    std::unique_ptr<Autopilot> pilot_;
    std::unique_ptr<DriverIntent> mind_;
    std::shared_ptr<synth::DriverCommand> command_;
    std::unique_ptr<synth::SyntheticDriver> person_;
    synth::BodyLayout body_;
    Controls intended_;
    GestureIntent intent_;
    bool calibrating_ = false;
    double lastT_ = -1.0;
    std::unique_ptr<synth::DriverHands> hands_;  ///< the hands' current (lagging) positions
};

}  // namespace hd
