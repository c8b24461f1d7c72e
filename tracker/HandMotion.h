#pragma once
// HandMotion: beyond the paper, a hand's own motion since the last frame, for a hand over the
// other forearm (Fig. 7, 1-b), where the skin under it is that arm's too. The median displacement
// of the corners of its luma (outline, knuckles, creases) within R1 of its centre, followed by
// OpenCV's pyramidal Lucas-Kanade. Unlike the skin centroid it does not care whose skin lies under
// the hand: a hand moving over the other, still forearm moves, the forearm does not.

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/HandTrack.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// Keeps `hand`'s luma patch (HandTrack::motionLuma) of this frame `img` for the next frame's
/// motion, only while the hand lies near `other`'s forearm rings (it is used from the first frame
/// it lies there); elsewhere it would cost a few us for nothing. No patch at the frame's edge.
void keepMotionPatch(const cv::Mat& img, HandTrack& hand, const HandTrack& other, const TrackerTuning& tuning);

/// The corners (cv::goodFeaturesToTrack with tuning's motionMaxCorners, motionCornerQuality and
/// motionCornerMinDistanceCells) within `radiusCells` of the centre of `luma` (8UC1), in `luma`'s
/// cells: the same corners as a search of the whole of `luma` under a disk mask, found on a crop.
std::vector<cv::Point2f> handCorners(const cv::Mat& luma, int radiusCells, const TrackerTuning& tuning);

/// The hand's displacement (pixels) from its kept patch to `img`; nothing without a patch or when
/// fewer than tuning.motionMinCorners corners are found or followed.
std::optional<cv::Point2f> handMotion(const cv::Mat& img, const HandTrack& hand, const TrackerTuning& tuning);

}  // namespace hd
