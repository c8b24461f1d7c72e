#pragma once
// HandAcquisition: finding hands to start from. On a reduced frame, the skin that is not already
// explained (the face and its neck, a tracked hand and its whole forearm) falls into blobs; each
// large one is a forearm with its hand, and the hand is the blob's end nearer the lap. Bare upper
// arms (BodyAnchors) are masked too; a blob that starts at the elbow of one is that arm's forearm,
// and its hand is the end farthest from the elbow along the blob.

#include <array>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/BodyAnchors.h"
#include "tracker/FaceTracker.h"
#include "tracker/HandTrack.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// A blob that may be a hand with its forearm.
struct HandCandidate {
    cv::Point2f palm;     ///< where the hand starts, pixels
    cv::Point2f towards;  ///< a point up its forearm (the chain starts that way), pixels
    float area;           ///< blob area, reduced-frame cells
    float side;           ///< image x relative to the face, pixels (< 0: the image's left)
    int hand = -1;        ///< the hand whose bare upper arm the blob hangs from (0 right, 1 left; -1: none)
    float armLengthPx = 0;  ///< with `hand`: the forearm's length from that arm's elbow along the blob, pixels
    cv::Point2f bodyEnd;    ///< the point that places it in the order (the palm; a raised forearm's elbow end)
    bool roomSized = false;  ///< larger than any arm (tuning.maxArmBlobDisks): the room's, a hand perhaps touching it
};

/// Of two blobs that hang from the same bare upper arm's elbow, whether `a` makes a better hand for
/// that arm than `b`: an arm-sized blob before one larger than any arm (a skin-coloured room the
/// arm runs into: its far end lies wherever the room ends); then one whose forearm runs at most
/// `maxArmPx` from the elbow before one that runs on farther; then, of two that fit, the longer
/// (the masks may cut a stub of the elbow's own skin off the forearm). False for two equally good.
bool betterArmCandidate(const HandCandidate& a, const HandCandidate& b, float maxArmPx);

/// A forearm held up (a wave, a gesture beside the face), as the two ends of a skin blob along its
/// principal axis: the upper end more than tuning.raisedHandAboveShouldersFaceR face radii above
/// the shoulders' line (BodyAnchors), the lower end (the elbow) more than one face radius below the
/// face's centre, the blob taller than wide between them and longer than tuning.raisedForearmMinR1
/// hand radii, and neither end within `margin` pixels of the frame's edges (the upper end of its top
/// and sides, endsAtSideOrTop; the lower end of its bottom: a wall cut by the frame). Its hand is
/// then the upper end.
/// Pixels.
bool isRaisedForearm(cv::Point2f upper, cv::Point2f lower, const FaceTrack& face, float handRadius, cv::Size frame,
                     float margin, const TrackerTuning& tuning);

/// An arm hanging down from its elbow (a person standing, or sitting back with a hand lowered), as
/// the two ends of a skin blob along its principal axis: the blob more than
/// tuning.hangingArmSteepness times taller than wide between them and longer than
/// tuning.hangingArmMinR1 hand radii, its upper end within tuning.armFromElbowFaceR face radii of
/// `elbow` (an upper arm's, sleeved or bare), and its lower end more than `margin` pixels above the
/// frame's bottom (an arm cut by it may run on to a hand out of view, or into the room's skin).
/// Its hand is then the lower end: the lap rule took the upper end, the one nearer the lap, when
/// the hand hung below it. Pixels.
bool isHangingArm(cv::Point2f upper, cv::Point2f lower, cv::Point2f elbow, const FaceTrack& face, float handRadius,
                  cv::Size frame, float margin, const TrackerTuning& tuning);

/// R1 of a new hand: the calibrated R1 of the right hand, else of the left, else a fraction of
/// the face's radius.
float newHandRadius(const HandPair& hands, const FaceTrack& face, const TrackerTuning& tuning);

/// The cells of the reduced frame the hand search scans (tuning.reducedFrameWidthCells wide, finer
/// for small hands) for a frame of `frame` pixels and hands of R1 `handRadius`.
cv::Size reducedFrameCells(cv::Size frame, float handRadius, const TrackerTuning& tuning);

/// Skin on the reduced frame that nothing tracked explains.
struct UnexplainedSkin {
    cv::Mat mask;          ///< 8UC1, 255 = skin; the cells `cells` of the grid
    cv::Rect cells;        ///< the part of the grid the mask covers
    cv::Size gridSize;     ///< the whole reduced frame, cells
    float sx = 1, sy = 1;  ///< frame pixels per cell
};

/// The skin of `img` (8UC3) on reducedFrameCells() that is not the face and its neck, not a tracked
/// hand with its forearm (but hand `keepHand`'s, when one is named), not a bare upper arm of
/// `upperArms`, and not skin that `statics` found static; opened once (lone cells go). `pixels`:
/// only the cells over that part of the frame. `skinThreshold`: 0..255.
UnexplainedSkin unexplainedSkin(const cv::Mat& img, const FaceTrack& face, const HandPair& hands, const SkinModel& skin,
                                int skinThreshold, float handRadius, const std::array<UpperArm, 2>& upperArms,
                                const StaticBackground& statics, const TrackerTuning& tuning, int keepHand = -1,
                                std::optional<cv::Rect> pixels = std::nullopt);

/// The palm of the arm whose blob of `skin` lies under `handPos`, found as acquisition finds the
/// hand of a forearm that hangs from an elbow: the blob's far end from `elbow` along the blob, one
/// `handRadius` in. None when no skin lies under the hand, the blob is larger than `maxBlobDisks`
/// hand disks or cut by the edge of `skin`'s part (it runs on out of reach), or it does not start
/// within tuning.armFromElbowFaceR face radii of the elbow. Pixels.
std::optional<cv::Point2f> palmAtArmEnd(const UnexplainedSkin& skin, cv::Point2f handPos, float handRadius,
                                        cv::Point2f elbow, float maxBlobDisks, const FaceTrack& face,
                                        const TrackerTuning& tuning);

/// The candidates of `img` (8UC3), nearest the body first (bodyEnd to a point lapBelowFaceR below
/// the face). `handRadius`: newHandRadius(); `skinThreshold`: 0..255; `mirrored`:
/// TrackerSettings::mirrored; `upperArms`: findUpperArm() of each hand. Skin that `statics` found
/// static is left out, and a candidate beyond tuning.maxHandReachFaceR of the face is out of reach.
/// A blob that hangs from a bare upper arm's elbow and ends at the frame's side or top
/// (endsAtSideOrTop) goes on beyond the frame and makes no candidate. Of any other blob the hand is
/// the end nearer the lap, but the upper end of a raised forearm (isRaisedForearm) and the lower
/// end of an arm hanging from an elbow of `upperArms` that was seen (isHangingArm), or, where a
/// hand-sized blob starts within tuning.hangingHandGapR1 R1 below that end, the lower end of that
/// blob (a hand cut off the wrist by a watch band).
std::vector<HandCandidate> findHandCandidates(const cv::Mat& img, const FaceTrack& face, const HandPair& hands,
                                              const SkinModel& skin, int skinThreshold, bool mirrored, float handRadius,
                                              const std::array<UpperArm, 2>& upperArms, const StaticBackground& statics,
                                              const TrackerTuning& tuning);

}  // namespace hd
