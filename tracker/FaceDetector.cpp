#include "tracker/FaceDetector.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

namespace hd {

std::string findFaceCascade() {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("HANDDRIVE_FACE_CASCADE"); env && *env) candidates.emplace_back(env);
    for (const char* dir : {"/usr/share/opencv4/haarcascades/", "/usr/share/opencv/haarcascades/",
                            "/usr/local/share/opencv4/haarcascades/"})
        candidates.push_back(std::string(dir) + "haarcascade_frontalface_default.xml");
    std::error_code ec;
    for (const std::string& c : candidates)
        if (std::filesystem::is_regular_file(c, ec)) return c;
    return {};
}

struct FaceDetector::Impl {
    cv::CascadeClassifier cascade;
    int width = 160;
};

FaceDetector::FaceDetector(const std::string& cascadePath, int detectorWidth) : impl_(std::make_unique<Impl>()) {
    impl_->width = std::max(64, detectorWidth);
    const std::string path = cascadePath.empty() ? findFaceCascade() : cascadePath;
    if (path.empty()) {
        message_ = "face detector: no Haar cascade found (install Debian's opencv-data or set HANDDRIVE_FACE_CASCADE);"
                   " using the skin-colour prior to find the face";
        return;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        message_ = "face detector: no Haar cascade at " + path + "; using the skin-colour prior to find the face";
        return;
    }
    bool ok = false;
    try {
        ok = impl_->cascade.load(path);
    } catch (const cv::Exception&) {
        ok = false;
    }
    message_ = ok ? "face detector: " + path
                  : "face detector: cannot load Haar cascade " + path +
                        " (expected an OpenCV cascade XML); using the skin-colour prior to find the face";
}

FaceDetector::~FaceDetector() = default;

bool FaceDetector::available() const { return !impl_->cascade.empty(); }

std::optional<cv::Rect> FaceDetector::detect(const cv::Mat& bgr) {
    if (!available() || bgr.empty() || bgr.type() != CV_8UC3) return std::nullopt;
    try {
        const double s = std::min(1.0, static_cast<double>(impl_->width) / bgr.cols);
        cv::Mat small, grey;
        if (s < 1.0)
            cv::resize(bgr, small, cv::Size(), s, s, cv::INTER_AREA);
        else
            small = bgr;
        cv::cvtColor(small, grey, cv::COLOR_BGR2GRAY);
        cv::equalizeHist(grey, grey);
        std::vector<cv::Rect> faces;
        const int minSide = std::max(16, grey.rows / 8);
        impl_->cascade.detectMultiScale(grey, faces, 1.15, 3, 0, cv::Size(minSide, minSide));
        if (faces.empty()) return std::nullopt;
        cv::Rect best = faces.front();
        for (const cv::Rect& f : faces)
            if (f.area() > best.area()) best = f;
        const cv::Rect full(static_cast<int>(best.x / s), static_cast<int>(best.y / s),
                            static_cast<int>(best.width / s), static_cast<int>(best.height / s));
        return full & cv::Rect(0, 0, bgr.cols, bgr.rows);
    } catch (const cv::Exception&) {
        return std::nullopt;
    }
}

}  // namespace hd
