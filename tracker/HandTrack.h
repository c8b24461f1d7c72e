#pragma once
// HandTrack: what the tracker knows of one hand between frames (position, velocity, R1, its
// forearm chain, shape classifier, motion patch). Plain state; HandTracker, the chain model and
// HandIdentity update it.

#include <array>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/HandShapeClassifier.h"
#include "tracker/MotionFrame.h"

namespace hd {

struct HandTrack {
    static constexpr int kLongAgoFrames = 1000;  ///< "long ago" for frame counters (about 33 s)

    bool active = false;
    TrackState state = TrackState::Lost;
    cv::Point2f pos;        ///< palm centre, pixels
    cv::Point2f vel;        ///< pixels per frame
    float r = 0;            ///< R1, pixels
    float rCal = 0;         ///< R1 at calibration, pixels (0 = not calibrated)
    int calFrames = 0;      ///< frames that went into rCal
    float conf = 0;         ///< confidence 0..1
    int missFrames = 0;     ///< frames in a row without own skin
    int overlapFrames = 0;  ///< frames in a row this hand has overlapped the other one
    int sinceOverlapFrames = kLongAgoFrames;  ///< frames since it last overlapped the other one
    float chainMass = 0;    ///< forearm skin the rings saw this frame (ring areas)
    std::vector<SupportRing> rings;
    cv::Point2f elbow;  ///< far end of the chain when last seen clear of the other hand
    HandShapeClassifier shape;
    ShapeHistogram lastHist{};
    bool histValid = false;
    /// Luma around the hand at the end of the last frame, on a fixed grid, for its motion.
    cv::Rect motionArea;
    cv::Mat motionLuma;
};

/// The two hands: [0] = the person's right, [1] = the person's left.
using HandPair = std::array<HandTrack, 2>;

/// Image side of hand `hand` (0 right, 1 left) relative to the face: -1 = the image's left. The
/// person's right hand is on the image's left unless the camera mirrors.
inline float imageSideSign(int hand, bool mirrored) {
    const float sgn = hand == 0 ? -1.0f : 1.0f;
    return mirrored ? -sgn : sgn;
}

}  // namespace hd
