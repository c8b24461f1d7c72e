#pragma once
// PartMeasurement: the paper's Eq. 1-3 iterated mean-shift style inside a part's disk, on a
// SearchWindow, with the cells shared out between the parts (a power diagram: each cell goes to
// the part with the smallest normalised distance |p - X| / R). Beyond the paper: the palm prior
// (centre of the largest disk inside the hand's palm cells) and the hand's shape masks.

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/SearchWindow.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// Squared distance, pixels^2, from q to the segment from p to p + ab (`l2` = ab . ab; a point
/// for ab = 0).
inline float segmentDist2(cv::Point2f q, cv::Point2f p, cv::Point2f ab, float l2) {
    const float t = l2 > 0 ? std::clamp((q - p).dot(ab) / l2, 0.0f, 1.0f) : 0.0f;
    const cv::Point2f c = p + ab * t;
    const float dx = q.x - c.x, dy = q.y - c.y;
    return dx * dx + dy * dy;
}

/// A part competing for cells: a disk (centre p, radius r) or a capsule (a forearm segment from p
/// to b, radius r, between two consecutive support rings).
struct Competitor {
    cv::Point2f p;                       ///< centre, or one end of the segment, pixels
    float r;                             ///< radius, pixels
    cv::Point2f b{std::nanf(""), 0.0f};  ///< other end of the segment; NaN for a disk
    bool capsule() const { return !std::isnan(b.x); }
    /// The segment from p, pixels: b - p for a capsule, 0 for a disk.
    cv::Point2f axis() const { return capsule() ? b - p : cv::Point2f(0.0f, 0.0f); }
    /// Squared distance, pixels^2, from q to the centre (disk) or the segment (capsule).
    float dist2(cv::Point2f q) const {
        const cv::Point2f ab = axis();
        return segmentDist2(q, p, ab, ab.dot(ab));
    }
};

/// What measurePart found.
struct Measurement {
    bool valid = false;
    cv::Point2f p;                        ///< Eq. 3 centre, pixels
    float area = 0;                       ///< own skin area, frame px^2
    float fill = 0;                       ///< fraction of the disk of radius R that is skin (any owner)
    float ownFill = 0;                    ///< fraction of the disk of radius R that is own skin
    cv::Mat ownMask;                      ///< own skin cells within maxD (for the shape descriptor)
    cv::Mat coreMask;                     ///< own palm cells (fingers opened away)
    float palmRadiusCells = 0;            ///< radius of the largest disk inside the palm cells (grid cells)
    cv::Point2f palmCentre;               ///< its centre, frame px (valid when palmRadiusCells > 0)
    double mu20 = 0, mu02 = 0, mu11 = 0;  ///< second central moments of own skin, frame px^2
};

/// Mean-shift-like iterations of Eq. 1-3 from `start`, restricted to the part's disk (radius `r`,
/// cells out to `maxD` r) and its power-diagram cell against `others`. `wc`, `we`: Eq. 3 weights.
/// With `wantMask` the own and palm masks are gathered (out to tuning.shapeMaskReachR1 r) and,
/// when `palmWeight` > 0, the palm prior is blended in.
Measurement measurePart(const SearchWindow& w, cv::Point2f start, float r, float maxD,
                        const std::vector<Competitor>& others, float wc, float we, int iterations, bool wantMask,
                        const TrackerTuning& tuning, float palmWeight = 0.0f);

}  // namespace hd
