#pragma once
// TrackerSettings: plain data with defaults for hd::Tracker. Runtime state lives in the tracker.

#include <string>

namespace hd {

struct TrackerSettings {
    /// true when the camera image is mirrored (a "selfie" view): the person's right hand then
    /// appears on the image's right. Default false: unmirrored, the right hand is on the image's left.
    bool mirrored = false;

    /// Haar cascade for the face. Empty: look for Debian's opencv-data file at run time
    /// (/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml and a few other places).
    /// When none is found the tracker falls back to a generic skin prior and says so once in
    /// Tracker::faceDetectorMessage().
    std::string faceCascadePath;
    /// Width, pixels, of the reduced frame the face detector scans (only to start or restart).
    int detectorWidth = 160;
    /// Frames between two face-detector attempts while the face is lost (>= 1). Nominal frames of
    /// 1/30 s, counted from the frames' timestamps (TrackerTuning::nominalFrameRateHz).
    int detectorRetryFrames = 15;

    /// Side of the sampling grid every search window is resampled to (cells). The per-frame cost
    /// depends on this, not on the frame size. 16..128.
    int gridSize = 40;
    /// Half-side of a hand's search window, in units of the hand radius R1.
    float handWindowScale = 2.6f;
    /// Half-side of the face's search window, in units of the face radius.
    float faceWindowScale = 1.6f;

    /// Eq. 3 weights: colour centroid wc and edge centroid we.
    float colorWeight = 0.6f;
    float edgeWeight = 0.4f;
    /// Beyond the paper: weight of the palm prior (centre of the largest disk inside the hand's
    /// palm cells) against wc + we; 0 = the paper's Eq. 3 alone.
    float palmWeight = 1.0f;
    /// Number of support rings up each forearm (Eq. 4 chain), 0..8.
    int ringsPerArm = 5;
    /// Ring radius R2 relative to the hand radius at calibration (a constant once calibrated).
    float ringRadiusScale = 0.62f;

    /// Skin-probability threshold (0..1) on the back-projected histogram.
    float skinThreshold = 0.12f;
    /// Fraction of the new face histogram blended into the skin model per adaptation step, 0..1.
    float skinAdaptRate = 0.02f;
    /// Frames between two skin-model adaptations (from the tracked face); nominal frames of 1/30 s.
    int skinAdaptFrames = 10;

    /// Hand-shape decision: tracked frames (votes) in a row the other template must win before the
    /// shape flips.
    int shapeHysteresisFrames = 3;
    /// Margin by which the other template must be closer (histogram distance units, 0..1).
    float shapeMargin = 0.02f;

    /// Frames a part may stay occluded (predicted) before it is declared lost; nominal frames of
    /// 1/30 s (1.5 s by default), counted from the frames' timestamps.
    int maxOccludedFrames = 45;
};

}  // namespace hd
