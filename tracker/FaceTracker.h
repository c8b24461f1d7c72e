#pragma once
// FaceTracker: the face's room. Acquisition (the Haar detector, else the skin-blob fallback; the
// skin model and the background learnt from the face), then per frame the face's mean-shift
// (Eq. 1-3, colour only), its radius from the second moments, its roll from the eye line, and the
// face and neck as competitors for the hands' cells.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/FaceDetector.h"
#include "tracker/FrameClock.h"
#include "tracker/HandTrack.h"
#include "tracker/MotionFrame.h"
#include "tracker/PartMeasurement.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/TrackerSettings.h"
#include "tracker/TrackerTuning.h"

namespace hd {

/// What the tracker knows of the face between frames.
struct FaceTrack {
    bool active = false;
    TrackState state = TrackState::Lost;
    cv::Point2f pos;     ///< centre, pixels
    cv::Point2f vel;     ///< pixels per frame
    float r = 0;         ///< radius, pixels
    float rCal = 0;      ///< radius at calibration, pixels (0 = not calibrated)
    float rStart = 0;    ///< radius from the detection that started the track (bounds r)
    int calFrames = 0;   ///< frames that went into rCal
    float roll = 0;      ///< degrees, + = counter-clockwise in the image
    float conf = 0;      ///< confidence 0..1
    int missFrames = 0;  ///< frames in a row without the face's skin
    bool fromCascade = false;  ///< started from a Haar detection (its size is the face's, not a blob's)
    cv::Point2f anchor;        ///< with fromCascade: where the cascade last saw the face's centre, pixels
};

class FaceTracker {
public:
    /// `settings` and `tuning` must outlive the tracker (Tracker's own copies).
    FaceTracker(const TrackerSettings& settings, const TrackerTuning& tuning);
    FaceTracker(const FaceTracker&) = delete;
    FaceTracker& operator=(const FaceTracker&) = delete;

    const FaceTrack& face() const { return face_; }
    bool active() const { return face_.active; }
    const std::string& detectorMessage() const { return detector_.message(); }

    /// Forgets the face and when the detector last ran.
    void reset();
    /// Starts a face track at `centre` with radius `radius` (pixels).
    void start(cv::Point2f centre, float radius);
    /// Looks for the face (at most every TrackerSettings::detectorRetryFrames nominal frames of
    /// `clock` after the first frame): learns `skin` and the background from it, starts and settles
    /// the track. True when a face is being tracked afterwards. `framesSeen` counts the frames
    /// given to the tracker.
    bool acquire(const cv::Mat& img, const FrameClock& clock, std::int64_t framesSeen, SkinModel& skin,
                 const HandPair& hands);
    /// One frame of tracking (`acquiring`: settling a new track, more iterations, no smoothing),
    /// `clock.step()` nominal frames after the last. Adapts `skin` from the inner face every
    /// TrackerSettings::skinAdaptFrames nominal frames.
    void track(const cv::Mat& img, bool acquiring, const FrameClock& clock, SkinModel& skin, const HandPair& hands);
    /// Appends the face and, below it along its axis, the neck (skin too: a hand passing in front
    /// of the chin must not stay on it) to `c`. Nothing when no face is tracked.
    void appendCompetitors(std::vector<Competitor>& c) const;

private:
    const TrackerSettings& settings_;
    const TrackerTuning& tuning_;
    FaceDetector detector_;
    FaceTrack face_;
    std::int64_t lastDetectorFrame_;
    SearchWindow window_;  ///< reused buffers
};

}  // namespace hd
