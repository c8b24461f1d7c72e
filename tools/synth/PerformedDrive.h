#pragma once
// PerformedDrive: a person performing a recorded drive (`handdrive-synth --perform`): at each
// video frame they take the drive's controls at that moment and show them the way the game's demo
// driver does (game/app/DemoDriver), through DriverIntent (the wheel turned for the speed-sensitive
// lock, the left hand in a pedal zone) and synth::DriverHands (the hands' lag and wheel rate).
//
// Timeline: like the demo driver, the person first sits at rest for `getReadyS` (hands on the wheel
// at Neutral) so that the tracker acquires the hands in their rest pose; the drive then starts.
// Video time = telemetry time + getReadyS (1 s by default).

#include <vector>

#include "gesture/DriverIntent.h"
#include "synth/BodyModel.h"
#include "synth/DriverHands.h"
#include "synth/Scenario.h"
#include "tools/synth/TelemetryCsv.h"

namespace hd::synth {

struct PerformSettings {
    double getReadyS = 1.0;    ///< rest before the drive starts, s (the demo driver's getReadyS)
    GestureSettings gestures;  ///< the mapping the person has learned (the defaults)
    DriverIntentSettings intent;
    DriverHandsSettings hands;
    BodyLayout body;  ///< the person's proportions (the generator's default)
};

/// What the person does in one frame, and why.
struct PerformedFrame {
    double videoTimeS = 0.0;  ///< s from the video's start
    double driveTimeS = 0.0;  ///< telemetry time it shows: videoTimeS - getReadyS (< 0 while at rest)
    Controls controls;        ///< the drive's controls at driveTimeS (zero while at rest)
    GestureIntent intent;     ///< the pose the person means (wheel, zone, depth)
    DriverCommand command;    ///< what the hands are doing (lagging behind the intent)
};

class PerformedDrive {
public:
    /// `drive` must not be empty (readTelemetryCsv never returns an empty one).
    explicit PerformedDrive(std::vector<TelemetrySample> drive, PerformSettings settings = {});

    /// The person at video time `videoTimeS`; call with non-decreasing times (the hands' lag and the
    /// zone hold are stateful), once per frame.
    const PerformedFrame& at(double videoTimeS);

    /// Video length that shows the whole drive: getReadyS + the last row's time, s.
    double durationS() const;
    const PerformSettings& settings() const { return settings_; }

private:
    std::vector<TelemetrySample> drive_;
    PerformSettings settings_;
    DriverIntent mind_;
    DriverHands hands_;
    PerformedFrame frame_;
    double lastT_ = -1.0;
};

}  // namespace hd::synth
