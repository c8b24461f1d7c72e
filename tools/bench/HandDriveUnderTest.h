#pragma once
// HandDriveUnderTest: HandDrive's own tracker (hd::Tracker) behind the benchmark's interface.
// It initialises itself (face detection, skin model from the face), so the first frame's truth is
// ignored.

#include <memory>

#include "tools/synth/TrackerUnderTest.h"
#include "tracker/Tracker.h"

namespace hd::synth {

class HandDriveUnderTest final : public TrackerUnderTest {
public:
    /// `settings`: as a user would set them (e.g. `mirrored` for a selfie camera).
    explicit HandDriveUnderTest(TrackerSettings settings = {}) : settings_(std::move(settings)) {}
    std::string name() const override { return "HandDrive"; }
    void start(const cv::Mat&, const MotionFrame&) override { tracker_ = std::make_unique<Tracker>(settings_); }
    MotionFrame track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) override {
        if (!tracker_) tracker_ = std::make_unique<Tracker>(settings_);
        return tracker_->track(frame, frameIndex, timeS);
    }

private:
    TrackerSettings settings_;
    std::unique_ptr<Tracker> tracker_;  // rebuilt per clip: nothing learned leaks between clips
};

}  // namespace hd::synth
