#pragma once
// FaceDetector: finds the face to start (or restart) tracking. A Haar cascade from Debian's
// opencv-data on a reduced copy of the frame; it is never run on every frame (a full-frame scan
// of 640x480 costs ~170 ms here, the reduced 160-pixel-wide scan a few ms). When the reduced scan
// finds nothing, every fourth attempt also scans a frame of at most 640 pixels' width for faces
// down to 20 px (a person sitting back), confirms each with a second cascade (alt2), and picks the
// driver: large and central.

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

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string message_;
};

}  // namespace hd
