#include "tracker/FaceDetector.h"

#include <algorithm>
#include <cmath>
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

namespace {

/// `grey` turned by `deg` (OpenCV's sense: counter-clockwise in the image) about its middle, the
/// same size, edges replicated; `back` maps its pixels to `grey`'s.
cv::Mat turnedAboutMiddle(const cv::Mat& grey, double deg, cv::Mat& back) {
    const cv::Point2f middle(0.5f * static_cast<float>(grey.cols), 0.5f * static_cast<float>(grey.rows));
    const cv::Mat turn = cv::getRotationMatrix2D(middle, deg, 1.0);
    cv::Mat turned;
    cv::warpAffine(grey, turned, turn, grey.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::invertAffineTransform(turn, back);
    return turned;
}

/// `p` mapped by the 2x3 affine `m` (CV_64F).
cv::Point2d mapped(const cv::Mat& m, cv::Point2d p) {
    return {m.at<double>(0, 0) * p.x + m.at<double>(0, 1) * p.y + m.at<double>(0, 2),
            m.at<double>(1, 0) * p.x + m.at<double>(1, 1) * p.y + m.at<double>(1, 2)};
}

}  // namespace

struct FaceDetector::Impl {
    cv::CascadeClassifier cascade;
    cv::CascadeClassifier verifier;  ///< a second, differently trained cascade (alt2) beside the first
    int width = 160;

    /// Faces too small for the reduced scan, on the full frame turned by `rollDeg` about its
    /// middle (0: upright): every candidate from `smallest` px up to what the reduced scan would
    /// have seen, confirmed by the verifier, the driver picked.
    std::optional<cv::Rect> detectSmall(const cv::Mat& grey, int largest, double rollDeg) {
        if (rollDeg == 0.0) return detectAtRoll(grey, cv::Mat(), largest);
        cv::Mat back;
        const cv::Mat turned = turnedAboutMiddle(grey, rollDeg, back);
        return detectAtRoll(turned, back, largest);
    }

    /// The driver's face on `grey` (the frame turned about its middle, or upright; `back` maps
    /// its pixels to the upright frame's, empty when upright; both frames have the same size):
    /// confirmed candidates; of two that overlap, the one with more cascade hits (a larger window
    /// half over a face and half over a crowd behind it also gets hits: messi5 of the real set);
    /// none whose centre is in the bottom kLowFaceShare of the frame (the driver's chest and hands
    /// are below the face; skin-coloured clothing turned by 20 degrees gave confirmed "faces" in
    /// the lap); of the rest, the largest and most central. In upright pixels: the candidate's
    /// square about its centre turned back.
    std::optional<cv::Rect> detectAtRoll(const cv::Mat& grey, const cv::Mat& back, int largest) {
        std::vector<cv::Rect> faces;
        std::vector<int> hits;
        cascade.detectMultiScale(grey, faces, hits, 1.2, 4, 0, cv::Size(kSmallestFacePx, kSmallestFacePx),
                                 cv::Size(largest, largest));
        auto uprightCentre = [&](const cv::Rect& f) {
            const cv::Point2d c(f.x + 0.5 * f.width, f.y + 0.5 * f.height);
            return back.empty() ? c : mapped(back, c);
        };
        std::vector<std::size_t> confirmed;
        for (std::size_t k = 0; k < faces.size(); ++k)
            if (uprightCentre(faces[k]).y <= (1.0 - kLowFaceShare) * grey.rows && verified(grey, faces[k]))
                confirmed.push_back(k);
        std::optional<cv::Point2d> bestCentre;
        int bestSide = 0;
        double bestScore = 0.0;
        const cv::Point2d middle(0.5 * grey.cols, 0.5 * grey.rows);
        const double halfDiag = 0.5 * std::hypot(grey.cols, grey.rows);
        for (const std::size_t k : confirmed) {
            const cv::Rect& f = faces[k];
            const bool outvoted = std::any_of(confirmed.begin(), confirmed.end(), [&](std::size_t j) {
                const int overlap = (faces[j] & f).area();
                return j != k && hits[j] > hits[k] && 4 * overlap >= std::min(faces[j].area(), f.area());
            });
            if (outvoted) continue;
            // The driver: large and central (a face in a poster or a passer-by at the edge loses).
            const cv::Point2d c = uprightCentre(f);
            const double score = f.area() * (1.0 - 0.5 * std::hypot(c.x - middle.x, c.y - middle.y) / halfDiag);
            if (score > bestScore) bestScore = score, bestCentre = c, bestSide = f.width;
        }
        if (!bestCentre) return std::nullopt;
        const cv::Rect face = cv::Rect(static_cast<int>(std::lround(bestCentre->x - 0.5 * bestSide)),
                                       static_cast<int>(std::lround(bestCentre->y - 0.5 * bestSide)), bestSide, bestSide) &
                              cv::Rect(0, 0, grey.cols, grey.rows);
        if (face.empty()) return std::nullopt;
        return face;
    }

    /// The verifier must also see a face in the candidate's neighbourhood (padded by half its size).
    bool verified(const cv::Mat& grey, const cv::Rect& f) {
        if (verifier.empty()) return true;
        const cv::Rect padded = cv::Rect(f.x - f.width / 2, f.y - f.height / 2, 2 * f.width, 2 * f.height) & cv::Rect(0, 0, grey.cols, grey.rows);
        std::vector<cv::Rect> found;
        const int minSide = std::max(kSmallestFacePx - 4, f.width * 2 / 3);
        verifier.detectMultiScale(grey(padded), found, 1.1, 2, 0, cv::Size(minSide, minSide));
        return !found.empty();
    }

    static constexpr int kSmallestFacePx = 20;  ///< a person sitting back far enough for both hands at 320x240
    /// The full-frame scan's cycle of detector attempts: upright, turned one way, turned the other,
    /// then one attempt with the reduced scan alone. A tilted head gets no frontal hits upright
    /// (mediapipe_sitting of the real set); one turned scan per attempt keeps the longest attempt
    /// as long as the upright scan's.
    static constexpr int kSmallScanCycle = 4;
    static constexpr double kTurnedScanDeg = 20.0;  ///< frontal cascades find faces to about +-15 deg of roll
    static constexpr double kLowFaceShare = 0.25;   ///< no driver's face is centred in this bottom share of the frame
    int attempts = 0;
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
    if (ok) {
        // The verifier lives beside the main cascade (Debian's opencv-data ships both).
        const std::string alt2 = (std::filesystem::path(path).parent_path() / "haarcascade_frontalface_alt2.xml").string();
        try {
            if (std::filesystem::is_regular_file(alt2, ec)) impl_->verifier.load(alt2);
        } catch (const cv::Exception&) {
        }
    }
    message_ = ok ? "face detector: " + path + (impl_->verifier.empty() ? "" : " (small faces confirmed by haarcascade_frontalface_alt2)")
                  : "face detector: cannot load Haar cascade " + path +
                        " (expected an OpenCV cascade XML); using the skin-colour prior to find the face";
}

FaceDetector::~FaceDetector() = default;

bool FaceDetector::available() const { return !impl_->cascade.empty(); }

namespace {

/// `bgr` scaled by `scale` (<= 1), grey, histogram-equalised: what the cascades look at.
cv::Mat equalisedGrey(const cv::Mat& bgr, double scale) {
    cv::Mat small, grey;
    if (scale < 1.0)
        cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
    else
        small = bgr;
    cv::cvtColor(small, grey, cv::COLOR_BGR2GRAY);
    cv::equalizeHist(grey, grey);
    return grey;
}

/// A rectangle found at `scale`, in full-frame pixels, clipped to the frame.
cv::Rect toFullFrame(const cv::Rect& r, double scale, const cv::Mat& bgr) {
    const cv::Rect full(static_cast<int>(r.x / scale), static_cast<int>(r.y / scale), static_cast<int>(r.width / scale),
                        static_cast<int>(r.height / scale));
    return full & cv::Rect(0, 0, bgr.cols, bgr.rows);
}

}  // namespace

std::optional<cv::Rect> FaceDetector::detect(const cv::Mat& bgr) {
    lastReduced_ = false;
    if (!available() || bgr.empty() || bgr.type() != CV_8UC3) return std::nullopt;
    try {
        const double s = std::min(1.0, static_cast<double>(impl_->width) / bgr.cols);
        const cv::Mat grey = equalisedGrey(bgr, s);
        std::vector<cv::Rect> faces;
        const int minSide = std::max(16, grey.rows / 8);
        impl_->cascade.detectMultiScale(grey, faces, 1.15, 3, 0, cv::Size(minSide, minSide));
        if (faces.empty()) {
            // Nothing the reduced scan can see: three attempts in four, look for a smaller face on
            // a frame at most 640 pixels wide (a 20 px face there), upright or turned (the scan
            // costs tens of ms, so it runs only on a retry while no face is found).
            const int phase = impl_->attempts++ % Impl::kSmallScanCycle;
            if (s >= 1.0 || phase == Impl::kSmallScanCycle - 1) return std::nullopt;
            const double roll = phase == 0 ? 0.0 : (phase == 1 ? Impl::kTurnedScanDeg : -Impl::kTurnedScanDeg);
            const double fs = std::min(1.0, 640.0 / bgr.cols);
            // Up to three times the smallest face the reduced scan looks for: a face just over
            // that size gets too few hits there to count (2-4 at 25 px, measured on the synthetic
            // faces), and a skin-coloured wall behind it can merge it with the wall for the skin
            // fallback.
            const int largest = static_cast<int>(std::ceil(3.0 * minSide * fs / s)) + 8;
            const auto distant = impl_->detectSmall(equalisedGrey(bgr, fs), largest, roll);
            if (!distant) return std::nullopt;
            return toFullFrame(*distant, fs, bgr);
        }
        lastReduced_ = true;
        cv::Rect best = faces.front();
        for (const cv::Rect& f : faces)
            if (f.area() > best.area()) best = f;
        return toFullFrame(best, s, bgr);
    } catch (const cv::Exception&) {
        return std::nullopt;
    }
}

std::optional<cv::Rect> FaceDetector::verify(const cv::Mat& bgr, cv::Rect candidate, const FaceVerifyParams& p,
                                             double rollDeg) {
    if (!available() || bgr.empty() || bgr.type() != CV_8UC3 || candidate.width < 2 || candidate.height < 2 ||
        p.faceWidthPx < 8)
        return std::nullopt;
    try {
        const int px = static_cast<int>(p.padding * static_cast<float>(candidate.width));
        const int py = static_cast<int>(p.padding * static_cast<float>(candidate.height));
        const cv::Rect region =
            cv::Rect(candidate.x - px, candidate.y - py, candidate.width + 2 * px, candidate.height + 2 * py) &
            cv::Rect(0, 0, bgr.cols, bgr.rows);
        if (region.width < 8 || region.height < 8) return std::nullopt;
        cv::Mat grey0;
        cv::cvtColor(bgr(region), grey0, cv::COLOR_BGR2GRAY);
        cv::Mat back;  // turned region -> upright region (empty: not turned)
        if (rollDeg != 0.0) grey0 = turnedAboutMiddle(grey0, -rollDeg, back);
        // The cascades answer differently a few per cent of scale apart on a face near their
        // window's size: a few scales, the first that finds a face of the candidate's size wins.
        double width = p.faceWidthPx;
        for (int k = 0; k < std::max(1, p.scales); ++k, width *= p.scaleStep) {
            const double s = width / candidate.width;
            cv::Mat grey;
            cv::resize(grey0, grey, cv::Size(), s, s, s < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
            cv::equalizeHist(grey, grey);
            std::vector<cv::Rect> faces;
            const int largest = static_cast<int>(width * 1.5);
            impl_->cascade.detectMultiScale(grey, faces, 1.1, p.minNeighbours, 0, cv::Size(), cv::Size(largest, largest));
            std::optional<cv::Rect> best;
            for (const cv::Rect& f : faces) {
                cv::Rect full(region.x + static_cast<int>(f.x / s), region.y + static_cast<int>(f.y / s),
                              static_cast<int>(f.width / s), static_cast<int>(f.height / s));
                if (!back.empty()) {
                    const cv::Point2d u = mapped(back, {(f.x + 0.5 * f.width) / s, (f.y + 0.5 * f.height) / s});
                    full.x = region.x + static_cast<int>(std::lround(u.x - 0.5 * full.width));
                    full.y = region.y + static_cast<int>(std::lround(u.y - 0.5 * full.height));
                }
                const cv::Point c(full.x + full.width / 2, full.y + full.height / 2);
                // Inside the candidate, and of its size: a nose or a mouth is no face.
                if (!candidate.contains(c) ||
                    static_cast<float>(full.width) < p.minWidthShare * static_cast<float>(candidate.width))
                    continue;
                if (!best || full.area() > best->area()) best = full & cv::Rect(0, 0, bgr.cols, bgr.rows);
            }
            if (best) return best;
        }
        return std::nullopt;
    } catch (const cv::Exception&) {
        return std::nullopt;
    }
}

}  // namespace hd
