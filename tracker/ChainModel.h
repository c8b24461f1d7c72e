#pragma once
// ChainModel: the paper's support-track parts (Eq. 4). A chain of N ring-shaped parts runs up
// each forearm from the hand; every frame each ring is pulled back to touch its parent:
//   X2 = ((R1 + R2) * X2' + (D' - R1 - R2) * X1) / D',   D' = |X2' - X1|              (Eq. 4)
// where X1 is the parent's new centre, X2' the ring's own (measured or previous) centre, R1 the
// parent's radius and R2 the ring's: X2 is the point of the ray X1 -> X2' at distance R1 + R2
// from X1, i.e. the ring slides along that ray until it touches its parent. (The brief writes the
// weights the other way round, ((R1+R2) X1 + (D'-R1-R2) X2') / D'; that point lies D' - R1 - R2
// from X1 and touches only when D' = 2 (R1 + R2), so the touching form is the one implemented.)

//
// Beyond the paper, the forearm is treated as rigid (fitForearm): the rings' skin votes for one
// forearm direction, which turns slowly and stays pointed at the elbow anchor.

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/HandTrack.h"
#include "tracker/MotionFrame.h"
#include "tracker/PartMeasurement.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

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

// ---- The chain of a tracked hand -------------------------------------------------------------

/// True when p is closer than reach + ringScale ring radii to one of `rings` (pixels).
bool nearRings(cv::Point2f p, const std::vector<SupportRing>& rings, float reach, float ringScale = 1.0f);

/// Appends the forearm as the chain draws it to `c`: capsules between consecutive rings, continued
/// one ring beyond the last (the forearm goes on towards the elbow).
void appendForearm(std::vector<Competitor>& c, const HandTrack& hand);

/// One frame of the hand's chain: each ring's X2' from the skin of one window over the whole
/// forearm (cells owned by `others` left out), the rings' votes giving one forearm direction that
/// turns at most tuning.maxForearmTurnDeg from the last and stays within tuning.maxElbowAngleDeg
/// of the hand-to-elbow direction; then Eq. 4 down the chain along it. Sets hand.chainMass.
/// `skinThreshold`: 0..255; `w`: reused buffers. Nothing for an inactive hand or an empty chain.
void fitForearm(const cv::Mat& img, HandTrack& hand, const std::vector<Competitor>& others, const SkinModel& skin,
                int skinThreshold, SearchWindow& w, const TrackerTuning& tuning);

/// Moves the hand's elbow anchor slowly towards its chain's far end, when the rings saw enough
/// forearm this frame (call while the hand is clear of the other one).
void updateElbowAnchor(HandTrack& hand, const TrackerTuning& tuning);

}  // namespace hd
