#include "tools/synth/CamShiftBaseline.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace hd::synth {

namespace {

constexpr int kBins = 32;
const int kChannels[] = {1, 2};  // Cr, Cb: chroma only, so brightness changes matter less
const int kHistSize[] = {kBins, kBins};
const float kRange[] = {0.0f, 256.0f};
const float* kRanges[] = {kRange, kRange};

cv::Rect windowAt(const PartEstimate& p, cv::Size frame) {
    const int half = std::max(2, static_cast<int>(std::lround(p.radius * 1.2f)));
    return cv::Rect(static_cast<int>(std::lround(p.x)) - half, static_cast<int>(std::lround(p.y)) - half, 2 * half, 2 * half) &
           cv::Rect(0, 0, frame.width, frame.height);
}

}  // namespace

void CamShiftBaseline::start(const cv::Mat& firstFrame, const MotionFrame& firstTruth) {
    cv::cvtColor(firstFrame, ycc_, cv::COLOR_BGR2YCrCb);
    // Skin sample: discs inside the true hands and face.
    cv::Mat mask = cv::Mat::zeros(firstFrame.size(), CV_8UC1);
    for (PartId id : kAllParts) {
        const PartEstimate& p = firstTruth[id];
        cv::circle(mask, cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))),
                   std::max(1, static_cast<int>(std::lround(p.radius * 0.7f))), cv::Scalar(255), cv::FILLED);
        const auto k = static_cast<std::size_t>(id);
        startWindow_[k] = window_[k] = windowAt(p, firstFrame.size());
        startRadius_[k] = p.radius;
    }
    cv::calcHist(&ycc_, 1, kChannels, mask, hist_, 2, kHistSize, kRanges);
    cv::normalize(hist_, hist_, 0, 255, cv::NORM_MINMAX);
}

MotionFrame CamShiftBaseline::track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) {
    MotionFrame out;
    out.frameIndex = frameIndex;
    out.timeS = timeS;
    for (PartId id : kAllParts) out[id].part = id;
    if (frame.empty() || frame.type() != CV_8UC3 || hist_.empty()) return out;  // all Lost
    cv::cvtColor(frame, ycc_, cv::COLOR_BGR2YCrCb);
    cv::calcBackProject(&ycc_, 1, kChannels, hist_, backProjection_, kRanges);
    const cv::Rect whole(0, 0, frame.cols, frame.rows);
    for (PartId id : kAllParts) {
        const auto k = static_cast<std::size_t>(id);
        PartEstimate& e = out[id];
        cv::Rect& w = window_[k];
        if ((w & whole).area() < 4) w = startWindow_[k];  // collapsed: restart where it began
        const cv::RotatedRect box =
            cv::CamShift(backProjection_, w, cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 10, 1.0));
        if (w.area() < 4 || box.size.area() <= 0.0f) {
            e.state = TrackState::Lost;
            continue;
        }
        e.state = TrackState::Tracking;
        e.x = box.center.x;
        e.y = box.center.y;
        e.radius = 0.5f * std::sqrt(box.size.area());
        e.z = startRadius_[k] > 0 ? e.radius / startRadius_[k] : 1.0f;
        e.confidence = 0.5f;
        e.shape = HandShape::Unknown;
        if (id == PartId::Face) {
            // Roll from the box's long axis, taken pointing up: for a counter-clockwise roll of
            // theta the face's up axis is (-sin theta, -cos theta) in image coordinates.
            cv::Point2f pts[4];
            box.points(pts);
            cv::Point2f a = pts[1] - pts[0], b = pts[2] - pts[1];
            cv::Point2f v = std::hypot(a.x, a.y) >= std::hypot(b.x, b.y) ? a : b;
            if (v.y > 0) v = -v;
            e.rollDeg = static_cast<float>(std::atan2(-v.x, -v.y) * 180.0 / std::numbers::pi);
        }
    }
    return out;
}

}  // namespace hd::synth
