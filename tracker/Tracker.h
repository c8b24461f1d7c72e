#pragma once
// Tracker: the paper's colour-and-edge tracker with the chain model. Frames in, MotionFrame out.
// (Declaration agreed between modules; the implementation lives in Tracker.cpp.)

#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "tracker/MotionFrame.h"
#include "tracker/TrackerSettings.h"

namespace hd {

class Tracker {
public:
    explicit Tracker(const TrackerSettings& settings = {});
    ~Tracker();
    Tracker(const Tracker&) = delete;
    Tracker& operator=(const Tracker&) = delete;

    /// Tracks one frame (8-bit BGR; other formats are converted or reported as Lost, never a crash).
    /// `timeS` is the frame's timestamp from its source, seconds.
    MotionFrame track(const cv::Mat& frame, std::int64_t frameIndex, double timeS);

    /// Forgets everything learned (skin model, positions); the next frame starts from scratch.
    void reset();

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace hd
