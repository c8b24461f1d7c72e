#pragma once
// ChainModel: the paper's support-track parts (Eq. 4). A chain of N ring-shaped parts runs up
// each forearm from the hand; every frame each ring is pulled back to touch its parent:
//   X2 = ((R1 + R2) * X2' + (D' - R1 - R2) * X1) / D',   D' = |X2' - X1|              (Eq. 4)
// where X1 is the parent's new centre, X2' the ring's own (measured or previous) centre, R1 the
// parent's radius and R2 the ring's: X2 is the point of the ray X1 -> X2' at distance R1 + R2
// from X1, i.e. the ring slides along that ray until it touches its parent. (The brief writes the
// weights the other way round, ((R1+R2) X1 + (D'-R1-R2) X2') / D'; that point lies D' - R1 - R2
// from X1 and touches only when D' = 2 (R1 + R2), so the touching form is the one implemented.)

#include <vector>

#include <opencv2/core/types.hpp>

#include "tracker/MotionFrame.h"

namespace hd {

/// Eq. 4 for one ring. `ringMeasured` is X2'. When D' == 0 the direction is undefined: the ring
/// is placed along `fallbackDir` (normalised here; if that is zero too, straight down, +y).
cv::Point2f placeRing(cv::Point2f parent, float parentRadius, cv::Point2f ringMeasured, float ringRadius,
                      cv::Point2f fallbackDir);

/// Applies Eq. 4 down a whole chain: ring 0 touches the hand, ring k touches ring k-1.
/// `measured[k]` is ring k's X2' (same size as `rings`). Rings keep their radii.
void relaxChain(cv::Point2f hand, float handRadius, std::vector<SupportRing>& rings,
                const std::vector<cv::Point2f>& measured, cv::Point2f fallbackDir);

/// A straight chain of `count` rings of radius `ringRadius` from the hand towards `towards`.
std::vector<SupportRing> straightChain(cv::Point2f hand, float handRadius, cv::Point2f towards, int count,
                                       float ringRadius);

}  // namespace hd
