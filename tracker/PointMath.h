#pragma once
// PointMath: the few 2-D vector helpers the tracker's rooms share (image coordinates, y down).

#include <cmath>

#include <opencv2/core/types.hpp>

#include "tracker/Centroid.h"

namespace hd {

/// Length of (dx, dy): std::hypot's value, inlined. For finite floats these are the bits of
/// glibc's hypotf, which computes it the same way in double (TrackerMathTest checks); the
/// per-cell loops call it often enough that the library call showed in profiles.
inline float length(float dx, float dy) {
    return static_cast<float>(std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy));
}

/// Distance between two points, pixels.
inline float dist(cv::Point2f a, cv::Point2f b) { return length(a.x - b.x, a.y - b.y); }

/// v normalised; `fallback` when v is (nearly) zero.
inline cv::Point2f unit(cv::Point2f v, cv::Point2f fallback = {0, 1}) {
    const float n = length(v.x, v.y);
    return n > 1e-6f ? v / n : fallback;
}

/// Direction of v, degrees (atan2 in image coordinates).
inline float angleDeg(cv::Point2f v) { return std::atan2(v.y, v.x) * 180.0f / static_cast<float>(CV_PI); }

/// Direction u turned back to within maxDeg of the reference direction.
inline cv::Point2f limitTurn(cv::Point2f u, cv::Point2f ref, float maxDeg) {
    const float turn = angleDiffDeg(angleDeg(u), angleDeg(ref));
    if (std::abs(turn) <= maxDeg) return u;
    const float a = (angleDeg(ref) + std::copysign(maxDeg, turn)) * static_cast<float>(CV_PI) / 180.0f;
    return {std::cos(a), std::sin(a)};
}

/// v damped by `keepPerFrame` once per frame, over `frames` frames (v itself for frames <= 0).
inline cv::Point2f decayed(cv::Point2f v, float keepPerFrame, int frames) {
    for (int k = 0; k < frames; ++k) v *= keepPerFrame;
    return v;
}

}  // namespace hd
