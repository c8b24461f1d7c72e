#pragma once
// FaceAcquisition: what (re)starting the face needs besides the Haar detector: a reduced copy of
// the frame, the skin-blob fallback face finder and the background sample weighed out of the
// skin model. They run only to start or restart, never per frame.

#include <optional>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/HandTrack.h"
#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// `img` (8UC3) reduced by nearest neighbour to `widthCells` wide (the aspect kept, at least
/// tuning.reducedFrameMinHeightCells high), in YCrCb.
cv::Mat reducedYCrCb(const cv::Mat& img, int widthCells, const TrackerTuning& tuning);

/// The background behind the person, sampled on the reduced frame `ycc` (frame pixels per cell
/// `sx`, `sy`), weighed out of `skin` (SkinModel::setBackground). Without `faceRect` (frame
/// pixels): the top band and two side bands of the upper part; with it: the whole frame but the
/// face, the neck and the active hands.
void learnBackground(SkinModel& skin, const cv::Mat& ycc, float sx, float sy, const cv::Rect* faceRect,
                     const HandPair& hands, const TrackerTuning& tuning);

/// Fallback face finder: the topmost large skin blob of a plausible size (a driver's face is
/// above the hands), as a rectangle of frame pixels. Learns the background first when the skin
/// model is still the generic prior. `skinThreshold`: 0..255.
std::optional<cv::Rect> faceFromSkin(const cv::Mat& img, SkinModel& skin, int skinThreshold, const HandPair& hands,
                                     const TrackerTuning& tuning);

}  // namespace hd
