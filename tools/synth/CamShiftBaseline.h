#pragma once
// CamShiftBaseline: the textbook OpenCV tracker the paper's method is compared with. A skin
// histogram in YCrCb chroma (Cr, Cb) learned from the first frame at the true part positions,
// back-projected each frame, and one cv::CamShift window per part (both hands and the face).
// No identities, no shapes, no occlusion reasoning: deliberately plain.

#include <array>

#include <opencv2/core/mat.hpp>

#include "tools/synth/TrackerUnderTest.h"

namespace hd::synth {

class CamShiftBaseline final : public TrackerUnderTest {
public:
    std::string name() const override { return "CamShift"; }
    void start(const cv::Mat& firstFrame, const MotionFrame& firstTruth) override;
    MotionFrame track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) override;

private:
    cv::Mat hist_;                      ///< 32x32 Cr-Cb histogram, scaled to 0..255
    std::array<cv::Rect, 3> window_{};  ///< per PartId
    std::array<cv::Rect, 3> startWindow_{};
    std::array<float, 3> startRadius_{};
    cv::Mat ycc_, backProjection_;
};

}  // namespace hd::synth
