#include "tracker/Centroid.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hd {

Centroid maskCentroid(const cv::Mat& mask) {
    if (mask.empty() || mask.type() != CV_8UC1) return {};
    // cv::moments is OpenCV's own SIMD-dispatched loop; binaryImage=true makes every non-zero
    // pixel weigh 1, which is exactly the pixel count of Eq. 1 / Eq. 2.
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 <= 0.0) return {};
    return {{static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)}, m.m00};
}

std::optional<cv::Point2f> blendCentroids(const Centroid& colour, const Centroid& edge, float wc, float we) {
    wc = std::max(wc, 0.0f);
    we = std::max(we, 0.0f);
    const bool c = colour.valid() && wc > 0.0f;
    const bool e = edge.valid() && we > 0.0f;
    if (c && e) return (colour.p * wc + edge.p * we) / (wc + we);
    if (c) return colour.p;
    if (e) return edge.p;
    // Weights zero but a centroid exists: fall back to what was measured rather than nothing.
    if (colour.valid()) return colour.p;
    if (edge.valid()) return edge.p;
    return std::nullopt;
}

float zFromRadius(float r, float rCalibrated) {
    if (!(rCalibrated > 0.0f) || !std::isfinite(r) || !std::isfinite(rCalibrated)) return 1.0f;
    return r / rCalibrated;
}

float wrapAngleDeg(float deg) {
    if (!std::isfinite(deg)) return 0.0f;
    float a = std::fmod(deg, 360.0f);
    if (a <= -180.0f) a += 360.0f;
    if (a > 180.0f) a -= 360.0f;
    return a;
}

float angleDiffDeg(float a, float b) { return wrapAngleDeg(a - b); }

float uprightRollDeg(double mu20, double mu02, double mu11) {
    if (mu11 == 0.0 && mu20 == mu02) return 0.0f;
    // Major-axis angle with y pointing up (flip the sign of mu11), then its tilt from vertical.
    const double phi = 0.5 * std::atan2(-2.0 * mu11, mu20 - mu02) * 180.0 / CV_PI;  // (-90, 90]
    double roll = phi - 90.0;                                                      // (-180, 0]
    if (roll <= -90.0) roll += 180.0;
    return static_cast<float>(roll);
}

float elongation(double mu20, double mu02, double mu11) {
    const double tr = mu20 + mu02;
    const double disc = std::sqrt(std::max(0.0, (mu20 - mu02) * (mu20 - mu02) + 4.0 * mu11 * mu11));
    const double l1 = 0.5 * (tr + disc), l2 = 0.5 * (tr - disc);
    if (!(l2 > 0.0) || !(l1 > 0.0)) return 1.0f;
    return static_cast<float>(std::sqrt(l1 / l2));
}

}  // namespace hd
