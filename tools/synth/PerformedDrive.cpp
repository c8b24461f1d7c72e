#include "tools/synth/PerformedDrive.h"

#include <utility>

namespace hd::synth {

PerformedDrive::PerformedDrive(std::vector<TelemetrySample> drive, PerformSettings settings)
    : drive_(std::move(drive)),
      settings_(settings),
      mind_(settings.gestures, settings.intent),
      hands_(settings.body, settings.hands) {
    frame_.command = hands_.command();
}

double PerformedDrive::durationS() const { return settings_.getReadyS + (drive_.empty() ? 0.0 : drive_.back().timeS); }

const PerformedFrame& PerformedDrive::at(double videoTimeS) {
    // The same steps as DemoDriver::decide, with the recorded drive in place of the live autopilot.
    const double dt = lastT_ < 0.0 ? 0.0 : videoTimeS - lastT_;
    lastT_ = videoTimeS;
    frame_.videoTimeS = videoTimeS;
    frame_.driveTimeS = videoTimeS - settings_.getReadyS;
    if (frame_.driveTimeS < 0.0 || drive_.empty()) {
        frame_.controls = Controls{};
        frame_.intent = GestureIntent{};
    } else {
        const TelemetrySample s = sampleAt(drive_, frame_.driveTimeS);
        frame_.controls = s.controls;
        frame_.intent = mind_.update(s.controls, s.speedMps, dt);
    }
    frame_.command =
        hands_.follow(wheelDegrees(frame_.intent), pedalZoneIndex(frame_.intent.zone), frame_.intent.depth, dt);
    return frame_;
}

}  // namespace hd::synth
