#pragma once
// BodyAnchors: the body that holds the hands. Each arm hangs from a shoulder, estimated from the
// face; an arm is shoulder - elbow - hand, so along a bare arm's skin blob the hand is the end
// farthest from its shoulder (measured along the blob: a forearm pointing at the camera looks
// short, and the elbow can lie farther from the shoulder in the image than the hand does).

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/FaceTracker.h"
#include "tracker/HandTrack.h"
#include "tracker/PartMeasurement.h"
#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// Shoulder joint of hand `hand` (0 = the person's right, 1 = the left), pixels, estimated from
/// the face: shoulderSidewaysFaceR face radii to the person's side, shoulderBelowFaceR below the
/// face's centre. The head's roll is ignored (a head rolls on the neck, the shoulders stay).
cv::Point2f shoulderOf(const FaceTrack& face, int hand, bool mirrored, const TrackerTuning& tuning);

/// True when `p` (pixels) lies on the face or its neck, where an arm's skin runs into theirs:
/// within stopFaceR face radii of the face's centre, or within neckHalfWidthFaceR to its sides
/// and down to neckDepthFaceR below it. False without a face.
bool onFaceOrNeck(cv::Point2f p, const FaceTrack& face, float stopFaceR, float neckHalfWidthFaceR,
                  float neckDepthFaceR);

/// True when an arm's skin that ends at `end` (pixels) may go on beyond a frame of `frame`
/// pixels: `end` lies within `margin` pixels of its left, right or top edge. Its hand is then out
/// of view, or the skin is not an arm's (the room's, beside the person). Not at the bottom edge:
/// a lowered hand is cut by it, and its end is the hand.
bool endsAtSideOrTop(cv::Point2f end, cv::Size frame, float margin);

/// One upper arm as the image shows it: shoulder to elbow.
struct UpperArm {
    cv::Point2f shoulder;  ///< pixels
    cv::Point2f elbow;     ///< pixels
    float radius = 0;      ///< half its width, pixels
    bool bare = false;     ///< its skin is seen (no sleeve over it): it is skin the hands do not own
    bool seen = false;     ///< enough of its middle and of the chest beside it was in view to judge `bare`
    /// The arm as a competitor for skin cells (a capsule).
    Competitor competitor() const { return {shoulder, radius, elbow}; }
};

/// Upper arm of hand `hand` in `img` (8UC3): it hangs from shoulderOf() upperArmFaceR face radii
/// long, turned within upperArmSwingDeg of straight down and upperArmOutward out (the angle with
/// the most skin along it); bare when at least bareUpperArmShare of the samples along its middle
/// are skin and the chest beside it is not (samples of both away from the hands and their forearm
/// chains, which may lie in front of them). `skinThreshold`: 0..255.
UpperArm findUpperArm(const cv::Mat& img, const FaceTrack& face, int hand, bool mirrored, const HandPair& hands,
                      const SkinModel& skin, int skinThreshold, const TrackerTuning& tuning);

/// The palm of a bare forearm that runs straight from `elbow` (tuning.forearmRay*): of the rays
/// from the elbow away from `shoulder`, the one with the longest run of skin in `img` (8UC3),
/// the palm forearmRayHandBackR1 hand radii back from its end. None when that ray is spoilt (it
/// reached the face, the neck, `other` when active, or the frame's edge, or ran on out of a
/// forearm's reach) or shorter than forearmRayMinFaceR. Unlike the blob's far end this needs no
/// mask of the other arm: where two bare forearms cross, each runs on straight through the
/// other (Fig. 7, 1-b). `skinThreshold`: 0..255. Pixels.
std::optional<cv::Point2f> straightForearmHand(const cv::Mat& img, const SkinModel& skin, int skinThreshold,
                                               cv::Point2f elbow, cv::Point2f shoulder, float handRadius,
                                               const FaceTrack& face, const HandTrack& other,
                                               const TrackerTuning& tuning);

/// The far end of one source's part of a blob (farEndsAlongBlob).
struct BlobFarEnd {
    bool valid = false;           ///< the source reached the blob
    cv::Point start;              ///< the blob cell nearest the source
    cv::Point end;                ///< the cell of the source's part farthest from `start` along the blob
    float length = 0;             ///< distance from `start` to `end` along the blob, cells
    std::vector<cv::Point> path;  ///< cells from `end` back to `start`
};

/// For each source (cell coordinates, e.g. a shoulder), the far end of a blob: distances are
/// measured inside the blob (`blob` 8UC1, non-zero = the blob, 8-connected steps of 1 and sqrt 2)
/// from the blob cell nearest that source; every cell belongs to the source it is nearest to
/// along the blob (two arms merged in one blob are split where they meet), and each source's far
/// end is the farthest cell of its own part. Sources are never invalid for a non-empty blob.
std::vector<BlobFarEnd> farEndsAlongBlob(const cv::Mat& blob, const std::vector<cv::Point2f>& sources);

/// The point of `path` (as in BlobFarEnd, end first) at least `back` cells from its first cell
/// along the path, or its last cell when the path is shorter. `path` must not be empty.
cv::Point2f pointBackAlongPath(const std::vector<cv::Point>& path, float back);

}  // namespace hd
