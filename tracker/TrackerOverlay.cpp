#include "tracker/TrackerOverlay.h"

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace hd {

void drawTrackerOverlay(cv::Mat& bgr, const MotionFrame& frame) {
    if (bgr.empty() || bgr.type() != CV_8UC3) return;
    const int thick = std::max(1, bgr.cols / 320);
    const double font = 0.35 * std::max(1, bgr.cols / 320);
    auto pt = [](float x, float y) { return cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))); };
    for (int h = 0; h < 2; ++h) {
        const PartEstimate& e = frame[h == 0 ? PartId::RightHand : PartId::LeftHand];
        if (e.state == TrackState::Lost) continue;
        const cv::Scalar col = h == 0 ? cv::Scalar(60, 60, 255) : cv::Scalar(255, 160, 40);
        // Chain: hand -> ring 0 -> ring 1 ... (Eq. 4 support parts)
        cv::Point prev = pt(e.x, e.y);
        for (const SupportRing& r : frame.chains[static_cast<std::size_t>(h)]) {
            const cv::Point c = pt(r.x, r.y);
            cv::line(bgr, prev, c, col, thick, cv::LINE_AA);
            cv::circle(bgr, c, std::max(1, static_cast<int>(r.radius)), col, thick, cv::LINE_AA);
            prev = c;
        }
        const cv::Scalar partCol = e.state == TrackState::Occluded ? cv::Scalar(160, 160, 160) : col;
        cv::circle(bgr, pt(e.x, e.y), std::max(1, static_cast<int>(e.radius)), partCol, thick + 1, cv::LINE_AA);
        cv::drawMarker(bgr, pt(e.x, e.y), partCol, cv::MARKER_CROSS, 6 * thick, thick);
        const std::string label = std::string(h == 0 ? "R " : "L ") + std::string(toString(e.shape)) + " z" +
                                  std::to_string(e.z).substr(0, 4);
        cv::putText(bgr, label, pt(e.x - e.radius, e.y - e.radius - 3), cv::FONT_HERSHEY_SIMPLEX, font, partCol, thick,
                    cv::LINE_AA);
    }
    const PartEstimate& f = frame[PartId::Face];
    if (f.state != TrackState::Lost) {
        const cv::Scalar col = f.state == TrackState::Occluded ? cv::Scalar(160, 160, 160) : cv::Scalar(80, 220, 80);
        const cv::Point c = pt(f.x, f.y);
        // Roll: + = counter-clockwise in the image, so the drawn ellipse turns by -roll (y down).
        cv::ellipse(bgr, c, cv::Size(static_cast<int>(0.87f * f.radius), static_cast<int>(1.14f * f.radius)), -f.rollDeg, 0,
                    360, col, thick, cv::LINE_AA);
        const float a = (f.rollDeg + 90.0f) * static_cast<float>(CV_PI) / 180.0f;
        cv::line(bgr, c, pt(f.x + std::cos(a) * f.radius, f.y - std::sin(a) * f.radius), col, thick, cv::LINE_AA);
        cv::putText(bgr, "roll " + std::to_string(static_cast<int>(std::lround(f.rollDeg))), pt(f.x - f.radius, f.y - 1.3f * f.radius),
                    cv::FONT_HERSHEY_SIMPLEX, font, col, thick, cv::LINE_AA);
    }
}

}  // namespace hd
