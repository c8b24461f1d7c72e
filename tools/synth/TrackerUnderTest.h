#pragma once
// TrackerUnderTest: what the accuracy benchmark needs from a tracker, so HandDrive's tracker and
// the OpenCV CamShift baseline run on the very same frames.

#include <cstdint>
#include <string>

#include <opencv2/core/mat.hpp>

#include "tracker/MotionFrame.h"

namespace hd::synth {

class TrackerUnderTest {
public:
    virtual ~TrackerUnderTest() = default;
    /// Short label for tables, e.g. "HandDrive", "CamShift".
    virtual std::string name() const = 0;
    /// Starts a new clip. `firstTruth` is the ground truth of `firstFrame`; trackers that
    /// initialise themselves (HandDrive) must ignore it, baselines may start from it.
    virtual void start(const cv::Mat& firstFrame, const MotionFrame& firstTruth) = 0;
    /// Tracks one frame (8-bit BGR). Frames come in order, the first one being the start frame.
    virtual MotionFrame track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) = 0;
};

}  // namespace hd::synth
