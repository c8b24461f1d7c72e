#pragma once
// FaceAcquisition: what (re)starting the face needs besides the Haar detector: a reduced copy of
// the frame, the skin-blob fallback face finder and the background sample weighed out of the
// skin model. They run only to start or restart, never per frame.

#include <optional>
#include <vector>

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

/// Fallback face finder: the large skin blobs of a plausible size, topmost first (a driver's face
/// is above the hands), at most tuning.maxFaceCandidates, each as the rectangle of frame pixels a
/// face there would have. They are candidates only: a skin-coloured wall or poster gives them too,
/// so each must be verified (FaceDetector::verify, hasEyeHoles) before it is taken. Learns the
/// background first when the skin model is still the generic prior. `skinThreshold`: 0..255.
std::vector<cv::Rect> faceCandidatesFromSkin(const cv::Mat& img, SkinModel& skin, int skinThreshold,
                                             const HandPair& hands, const TrackerTuning& tuning);

/// True when the cascade's face `face` agrees with the skin blob's rectangle `blob` (both frame
/// pixels): at least tuning.verifyKeepBlobWidthShare of its width and centred within
/// tuning.verifyKeepBlobOffsetShare of its width of its centre. Such a blob keeps its own
/// rectangle (the skin sample and the settling were tuned on it); a blob much wider or off the
/// face (merged with a skin-coloured patch beside it) gives way to the cascade's face.
bool blobAgreesWithFace(cv::Rect blob, cv::Rect face, const TrackerTuning& tuning);

/// Shape check of a face candidate `face` (frame pixels) of `img` (8UC3), where no Haar cascade
/// confirms it (no cascade file, or a face too small or too simply drawn for the cascades): in
/// the band of its upper part that holds the eyes, dark cells (darker than a fraction of the
/// candidate's median brightness: eyes, brows) on both sides of its middle, balanced, and few
/// overall. A skin-coloured patch of a wall is flat; the edge of a darker patch beside it is dark
/// on one side, or everywhere.
bool hasEyeFeatures(const cv::Mat& img, cv::Rect face, const TrackerTuning& tuning);

}  // namespace hd
