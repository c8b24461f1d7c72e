#pragma once
// GestureControls: one tracked MotionFrame in, the driving Controls out. The right hand turns the
// SteeringWheel, the left hand's height picks the PedalZones, hand-shape changes are HandButtons.
// Everything is measured in the body's own units (BodyFrame.h) from a smoothed face reference.
//
// Safe degradation when a hand is lost or occluded:
//   steering holds its last value for `steerHoldS`, then returns to centre by `steerCentreS`;
//   the pedals go to Neutral at once, and to Brake `brakeAfterS` after the loss;
//   when the hand is back its control blends in over `resumeBlendS`, so nothing jumps.
// With no face seen yet there is no body reference, and both hands count as missing.
//
// Pure: no clock, no device. Time comes from the frames' timestamps.

#include <string>
#include <vector>

#include "gesture/BodyFrame.h"
#include "gesture/GestureView.h"
#include "gesture/HandButtons.h"
#include "gesture/OneEuroFilter.h"
#include "gesture/PedalZones.h"
#include "gesture/SteeringWheel.h"
#include "input/InputConfig.h"
#include "input/KeyboardDriver.h"
#include "sim/Controls.h"
#include "tracker/MotionFrame.h"

namespace hd {

struct FailsafeSettings {
    float steerHoldS = 0.25f;   ///< steering keeps its last value this long after the hand is lost, s
    float steerCentreS = 1.0f;  ///< ... and is back at centre this long after the loss, s
    float brakeAfterS = 0.5f;   ///< pedals: Neutral at once, Brake (full) this long after the loss, s
    float resumeBlendS = 0.3f;  ///< a returning hand's control blends in over this long, s
};

struct GestureSettings {
    SteeringSettings steering;
    PedalZoneSettings pedals;
    FailsafeSettings failsafe;
    /// The keyboard's speed-sensitive lock (KeyboardDriver::lockAt): full hand travel gives the
    /// lock the keyboard could reach at this speed, so the car stays controllable at speed.
    KeyboardSettings speedLimit;
    HandButtonBindings buttons;
    bool mirrored = false;      ///< the camera image is mirrored (selfie view)
    /// Face reference: position (pixels) and radius (pixels) filters. The radius is the unit of
    /// every gesture length, so it is smoothed hard.
    OneEuroSettings facePositionFilter{0.8f, 0.01f, 1.0f};
    OneEuroSettings faceRadiusFilter{0.3f, 0.0f, 1.0f};
};

/// The player's config (controls file) applied over the defaults.
GestureSettings gestureSettingsFrom(const InputConfig& config, bool mirrored);

class GestureControls {
public:
    explicit GestureControls(GestureSettings settings = {});

    /// Reads one frame. `dtS`: seconds since the previous frame (from the frames' timestamps);
    /// `speedMps`: the car's signed forward speed, for the speed-sensitive lock.
    Controls update(const MotionFrame& motion, double dtS, float speedMps);

    /// The last controls produced.
    const Controls& controls() const { return controls_; }
    /// What the gestures look like in the image, for the overlay.
    const GestureView& view() const { return view_; }
    /// Hand-button events of the last frame.
    const std::vector<HandButtonEvent>& events() const { return buttons_.events(); }
    /// One line for the HUD while a hand is missing ("left hand missing: braking"); empty otherwise.
    const std::string& status() const { return status_; }
    const GestureSettings& settings() const { return settings_; }
    void reset();

private:
    float steerFromHand(const MotionFrame& motion, double dtS);
    PedalChoice pedalsFromHand(const MotionFrame& motion, double dtS);

    GestureSettings settings_;
    SteeringWheel wheel_;
    PedalZones zones_;
    HandButtons buttons_;
    KeyboardDriver lock_;
    OneEuroFilter faceX_, faceY_, faceR_;
    BodyFrame body_;
    bool hasBody_ = false;

    // Failsafe state, per hand: time since it was last measured, and the blend-in after a return.
    double steerMissingS_ = 0.0, pedalMissingS_ = 0.0;
    double steerSinceReturnS_ = 1e9;
    float steerAtLoss_ = 0.0f, steerAtReturn_ = 0.0f, steerOut_ = 0.0f;
    double wheelDtS_ = 0.0;  ///< time since the wheel's last measurement (filters need the real gap)
    bool steerWasMissing_ = true, pedalWasMissing_ = true;

    Controls controls_;
    GestureView view_;
    std::string status_;
};

}  // namespace hd
