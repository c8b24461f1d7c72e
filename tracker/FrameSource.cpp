#include "tracker/FrameSource.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tracker/OpenCvError.h"

namespace hd {

namespace {

bool parseInt(std::string_view s, int& out) {
    if (s.empty()) return false;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && p == s.data() + s.size();
}

}  // namespace

std::expected<cv::Size, std::string> parseFrameSize(const std::string& text) {
    const std::size_t x = text.find_first_of("xX");
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(std::string_view(text).substr(0, x), w) ||
        !parseInt(std::string_view(text).substr(x + 1), h))
        return std::unexpected("--size '" + text + "': expected WxH, e.g. 640x480");
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        return std::unexpected("--size '" + text + "': each side must be 16..8192 pixels");
    return cv::Size(w, h);
}

struct FrameSource::Impl {
    cv::VideoCapture cap;
};

FrameSource::~FrameSource() = default;

std::expected<std::unique_ptr<FrameSource>, std::string> FrameSource::open(const std::string& spec,
                                                                            std::optional<cv::Size> size) {
    std::unique_ptr<FrameSource> src(new FrameSource());
    src->impl_ = std::make_unique<Impl>();
    src->name_ = spec;
    src->size_ = size;
    try {
        if (spec.rfind("camera:", 0) == 0) {
            int index = -1;
            if (!parseInt(std::string_view(spec).substr(7), index) || index < 0)
                return std::unexpected("input '" + spec + "': expected camera:N with N a camera index >= 0");
            src->camera_ = true;
            // OpenCV's backends print their own multi-line warnings for a missing device; the one
            // line below says it all.
            const auto level = cv::utils::logging::getLogLevel();
            cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
            // Video4Linux only: a webcam on Linux is a V4L2 device. CAP_ANY would also try the
            // gphoto2 backend, which scans every USB device for a still camera (seconds, and it
            // leaks what it scanned) before saying there is none.
            const bool opened = src->impl_->cap.open(index, cv::CAP_V4L2) && src->impl_->cap.isOpened();
            cv::utils::logging::setLogLevel(level);
            if (!opened)
                return std::unexpected("input '" + spec + "': no camera with index " + std::to_string(index) +
                                       " could be opened");
        } else {
            std::error_code ec;
            if (!std::filesystem::is_regular_file(spec, ec))
                return std::unexpected("input '" + spec + "': no such video file (expected a video file or camera:N)");
            if (!src->impl_->cap.open(spec, cv::CAP_FFMPEG) || !src->impl_->cap.isOpened())
                return std::unexpected("input '" + spec + "': cannot decode as a video (corrupt or unsupported format)");
        }
        const double fps = src->impl_->cap.get(cv::CAP_PROP_FPS);
        if (std::isfinite(fps) && fps > 1.0 && fps < 1000.0) src->fps_ = fps;
    } catch (const cv::Exception& e) {
        return std::unexpected("input '" + spec + "': OpenCV error while opening: " + openCvErrorText(e));
    }
    // A file that opens but yields no first frame is as unusable as one that does not open:
    // read it now (and keep it) so that a corrupt file fails here with its name.
    auto first = src->next();
    if (!first) return std::unexpected(src->error_.empty() ? "input '" + spec + "': no frame could be read" : src->error_);
    src->pending_ = std::move(first);
    return src;
}

std::optional<SourceFrame> FrameSource::next() {
    if (pending_) {
        std::optional<SourceFrame> f = std::move(pending_);
        pending_.reset();
        return f;
    }
    if (!impl_ || !impl_->cap.isOpened()) return std::nullopt;
    SourceFrame f;
    try {
        if (!impl_->cap.read(f.image) || f.image.empty()) {
            if (index_ == 0)
                error_ = "input '" + name_ + "': no frame could be read (" +
                         (camera_ ? std::string("camera gives no images") : std::string("corrupt or empty video")) + ")";
            else if (camera_)
                error_ = "input '" + name_ + "': camera stopped delivering frames after " + std::to_string(index_);
            impl_->cap.release();
            return std::nullopt;
        }
        if (f.image.type() != CV_8UC3) {
            cv::Mat bgr;
            if (f.image.channels() == 1) cv::cvtColor(f.image, bgr, cv::COLOR_GRAY2BGR);
            else if (f.image.channels() == 4) cv::cvtColor(f.image, bgr, cv::COLOR_BGRA2BGR);
            else bgr = f.image;
            f.image = bgr;
        }
        if (size_ && f.image.size() != *size_) {
            cv::Mat r;
            cv::resize(f.image, r, *size_, 0, 0, cv::INTER_AREA);
            f.image = r;
        }
    } catch (const cv::Exception& e) {
        error_ = "input '" + name_ + "': OpenCV error while reading frame " + std::to_string(index_) + ": " + openCvErrorText(e);
        return std::nullopt;
    }
    f.index = index_;
    f.timeS = static_cast<double>(index_) / fps_;
    ++index_;
    return f;
}

}  // namespace hd
