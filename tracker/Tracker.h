#pragma once
// Tracker: the paper's colour-and-edge tracker with the chain model. Frames in, MotionFrame out.
// (Declaration agreed between modules; the implementation lives in Tracker.cpp.)
// How it works and what it adds to the paper: tracker/TRACKER.md.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/HandShapeClassifier.h"
#include "tracker/MotionFrame.h"
#include "tracker/TrackerSettings.h"

namespace hd {

class Tracker {
public:
    explicit Tracker(const TrackerSettings& settings = {});
    ~Tracker();
    Tracker(const Tracker&) = delete;
    Tracker& operator=(const Tracker&) = delete;

    /// Tracks one frame (8-bit BGR; other formats are converted or reported as Lost, never a crash).
    /// `timeS` is the frame's timestamp from its source, seconds.
    MotionFrame track(const cv::Mat& frame, std::int64_t frameIndex, double timeS);

    /// Forgets everything learned (skin model, positions); the next frame starts from scratch.
    void reset();

    /// Manual pick (fallback when no face is found automatically): `faceRect` (pixels) of `frame`
    /// (8-bit BGR) holds the person's face. Learns the skin model from it and starts the face there.
    /// Returns false, changing nothing, for an empty frame or a rectangle outside it.
    bool seedFace(const cv::Mat& frame, cv::Rect faceRect);

    /// Recalibrates a hand-shape template (Open or Fist) from that hand's current appearance.
    /// Returns false when the hand is not being tracked this frame.
    bool calibrateShape(PartId hand, HandShape shape);

    /// Press (open -> fist) and release (fist -> open) events of the last tracked frame.
    const std::vector<ShapeEvent>& shapeEvents() const;

    /// One line about the face detector: the cascade in use, or why none is and the fallback.
    const std::string& faceDetectorMessage() const;

    /// One line about the last frame's input when it was unusable (empty, wrong type, too small);
    /// empty when the frame was fine.
    const std::string& inputMessage() const;

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace hd
