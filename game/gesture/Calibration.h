#pragma once
// Calibration: the guided sequence that learns a player's GestureProfile. The player (or a video
// of one, or the demo driver) follows timed prompts:
//
//    0.0 -  2.5 s  rest      hold the wheel at rest, the left hand at rest
//    2.5 -  5.5 s  left      turn the wheel to full left and hold it
//    5.5 -  8.5 s  right     turn it to full right and hold it
//    8.5 - 10.5 s  raise     left hand raised high: full throttle
//   10.5 - 12.5 s  neutral   left hand at rest: hold speed
//   12.5 - 14.5 s  brake     left hand lower: brake
//   14.5 - 16.5 s  lower     left hand lowest: reverse
//   16.5 - 18.5 s  open      left hand back at rest, open
//   18.5 - 20.5 s  fist      left hand a fist
//
// Turn the wheel calmly (the tracker follows a hand turning the wheel at up to about 200 deg/s;
// faster, it can stay behind on the forearm at the bottom of the wheel).
//
// From the frames it fits the wheel (a circle through everything the right hand did), the rest
// angle and the two full-lock angles, and the four pedal heights (the borders go midway between
// them), and checks that the tracker tells the open hand from the fist (its shape templates are its
// own; the check says how often each was read right). Only the settled last part of each step is
// used, so the player has time to move. Every
// length is in face radii from the face (BodyFrame.h), so the profile holds at any distance.

#include <expected>
#include <string>
#include <string_view>
#include <vector>

#include "gesture/GestureProfile.h"
#include "tracker/MotionFrame.h"

namespace hd {

enum class CalibrationStep { Rest, FullLeft, FullRight, Raise, Neutral, Brake, Lower, OpenHand, Fist };

struct CalibrationPrompt {
    CalibrationStep step;
    double startS;      ///< from the start of the calibration
    double endS;
    std::string_view text;  ///< what to do, for the screen
};

/// The guided sequence, in order.
const std::vector<CalibrationPrompt>& calibrationSequence();
/// Total length of the sequence, s.
double calibrationDurationS();
/// The prompt at time t (s from the start); null once the sequence is over.
const CalibrationPrompt* calibrationPromptAt(double t);

class Calibration {
public:
    explicit Calibration(bool mirrored = false) : mirrored_(mirrored) {}

    /// Adds one tracked frame; its time is measured from the first frame added.
    void add(const MotionFrame& motion);
    /// True once frames cover the whole sequence.
    bool complete() const;
    /// Seconds of the sequence covered so far (0 before the first frame).
    double elapsedS() const { return samples_.empty() ? 0.0 : samples_.back().t; }
    /// Fits the profile. The error is one line naming the step that did not work and why
    /// ("calibration: full left: the wheel turned only 8 degrees, expected at least 20").
    std::expected<GestureProfile, std::string> finish() const;
    /// "wheel: hub 3.9 face radii below the face, ...; zones: ..." for the user.
    static std::string describe(const GestureProfile& profile);
    /// "hand shapes: open read as open in 95 % of the frames, fist as fist in 90 %", with a warning
    /// when either is under half (hand-shape buttons would misfire).
    std::string shapeReport() const;

private:
    struct Sample {
        double t;
        PartEstimate face, right, left;
    };
    bool mirrored_;
    double t0_ = -1.0;
    std::vector<Sample> samples_;
};

}  // namespace hd
