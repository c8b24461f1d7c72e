#pragma once
// DemoDriver: a synthetic person who drives the car with their hands, for `--input demo`, the
// headless main job and the end-to-end tests. The person "looks at the road" (the autopilot reads
// the car's state), decides what to do, and shows it the only way a HandDrive player can: by
// turning an invisible wheel and moving the left hand through the pedal zones, rendered by the
// project's generator (tools/synth). The car is driven by what the tracker and the gesture module
// make of those frames, never by the autopilot directly.
//
// The person uses the gesture module's own documented mapping backwards (steerToWheel,
// heightFor), as a player who has learned the defaults would, moves their hands with a human lag,
// and keeps a pedal zone for at least `minZoneHoldS`.

#include <cstdint>
#include <expected>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "gesture/GestureControls.h"
#include "sim/Autopilot.h"
#include "sim/Simulation.h"
#include "tools/synth/Scenario.h"
#include "tools/synth/SyntheticDriver.h"
#include "tracker/MotionFrame.h"

namespace hd {

struct DemoDriverSettings {
    int width = 640;             ///< frame size, pixels
    int height = 480;
    double fps = 30.0;           ///< frames per second of simulated time
    std::uint64_t seed = 1;      ///< clothing, noise
    double noiseSigma = 2.0;     ///< sensor noise, grey levels
    double durationS = 3600.0;   ///< longest drive the clip can hold, s
    double handLagS = 0.08;      ///< the person's hands follow their intention with this time constant, s
    double minZoneHoldS = 0.3;   ///< a pedal zone is held at least this long, s
    GestureSettings gestures;    ///< the mapping the person performs (the player's defaults)
    /// Where the tracker puts the face relative to the drawn face (its centre offset down and its
    /// radius, in drawn face radii): the person performs in the tracker's face units, as a
    /// calibrated player would. Measured on the standard person (see the lap test's report).
    double trackedFaceOffsetY = 0.03;
    double trackedFaceRadiusScale = 1.235;
};

class DemoDriver {
public:
    static std::expected<std::unique_ptr<DemoDriver>, std::string> create(const Simulation& sim, const DemoDriverSettings& settings);

    /// The person looks at the car as it is now and shows frame `index` (taken at index / fps):
    /// the image (8-bit BGR) and the generator's ground truth.
    bool frame(const Simulation& sim, std::int64_t index, cv::Mat& image, MotionFrame& truth);

    /// What the person meant in the last frame (the autopilot's wish, as pedal zone and wheel).
    const Controls& intended() const { return intended_; }
    /// The pedal zone the person is showing (what the gestures should read).
    PedalZone intendedZone() const { return zone_; }
    const synth::DriverCommand& command() const { return *command_; }
    const DemoDriverSettings& settings() const { return settings_; }

private:
    DemoDriver() = default;
    void decide(const Simulation& sim, double t);

    DemoDriverSettings settings_;
    std::unique_ptr<Autopilot> pilot_;
    std::shared_ptr<synth::DriverCommand> command_;
    std::unique_ptr<synth::SyntheticDriver> person_;
    synth::BodyLayout body_;
    KeyboardDriver lock_;
    Controls intended_;
    PedalZone zone_ = PedalZone::Neutral;
    double zoneSinceS_ = 0.0;
    double lastT_ = -1.0;
    double wheelDeg_ = 0.0, pedalY_ = 0.0;  ///< the hands' current (lagging) positions
};

}  // namespace hd
