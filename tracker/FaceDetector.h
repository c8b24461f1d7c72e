#pragma once
// FaceDetector: finds the face to start (or restart) tracking. A Haar cascade from Debian's
// opencv-data on a reduced copy of the frame; it is never run on every frame (a full-frame scan
// of 640x480 costs ~170 ms here, the reduced 160-pixel-wide scan a few ms). When the reduced scan
// finds nothing, three attempts in four also scan a frame of at most 640 pixels' width for faces
// down to 20 px (a person sitting back): upright, then turned by +20 degrees, then by -20 (a
// tilted head), one per attempt. Each candidate is confirmed by a second cascade (alt2); one that
// overlaps a candidate with more cascade hits is dropped; the driver is the largest and most
// central of the rest.

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace hd {

/// Where the frontal-face cascade is looked for when no path is given: $HANDDRIVE_FACE_CASCADE,
/// then Debian's /usr/share/opencv4/haarcascades/, then /usr/share/opencv/haarcascades/,
/// then /usr/local/share/opencv4/haarcascades/. Empty when none exists.
std::string findFaceCascade();

/// How FaceDetector::verify looks at a candidate (TrackerTuning's verify... fields).
struct FaceVerifyParams {
    int faceWidthPx = 40;       ///< the candidate's width at the first scale, pixels
    double scaleStep = 1.25;    ///< each further scale, times the last
    int scales = 3;             ///< scales tried
    float padding = 0.5f;       ///< the region around the candidate, its sides on each side
    int minNeighbours = 2;      ///< overlapping cascade hits that make a face
    float minWidthShare = 0.6f; ///< the face's width, at least this share of the candidate's
};

class FaceDetector {
public:
    /// `cascadePath` empty: findFaceCascade(). `detectorWidth`: width of the reduced frame, pixels.
    FaceDetector(const std::string& cascadePath, int detectorWidth);
    ~FaceDetector();
    FaceDetector(const FaceDetector&) = delete;
    FaceDetector& operator=(const FaceDetector&) = delete;

    bool available() const;
    /// One line: which cascade is used, or why none is and what the fallback is.
    const std::string& message() const { return message_; }
    /// The largest face in an 8-bit BGR frame, in full-frame pixels; nullopt when none or unavailable.
    std::optional<cv::Rect> detect(const cv::Mat& bgr);
    /// True when the last detect() found its face on the reduced frame (false: on the full-frame
    /// scan for smaller faces, or nothing).
    bool lastFromReducedScan() const { return lastReduced_; }
    /// Verifies a face candidate `candidate` (full-frame pixels, e.g. a skin blob): the cascade
    /// runs on the candidate padded by `p.padding` of its size on each side, scaled so that the
    /// candidate's width becomes `p.faceWidthPx`, then that times `p.scaleStep`, ... (`p.scales`
    /// scales; faces from the cascade's window up to 1.5 times that width), needing
    /// `p.minNeighbours` overlapping hits. The largest frontal face centred inside the candidate
    /// and at least `p.minWidthShare` of its width, in full-frame pixels; nullopt when there is
    /// none or no cascade. About a millisecond a scale: the region is small whatever the frame.
    /// `rollDeg` != 0: a head rolled that far (+ = counter-clockwise in the image): the region is
    /// first turned upright about its middle, and the face's centre turned back (its square stays
    /// upright).
    std::optional<cv::Rect> verify(const cv::Mat& bgr, cv::Rect candidate, const FaceVerifyParams& p,
                                   double rollDeg = 0.0);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string message_;
    bool lastReduced_ = false;
};

}  // namespace hd
