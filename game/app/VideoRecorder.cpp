#include "app/VideoRecorder.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace hd {

struct VideoRecorder::Impl {
    cv::VideoWriter writer;
    cv::Mat bgr;
    int width = 0, height = 0;
    std::string path;
};

std::expected<std::unique_ptr<VideoRecorder>, std::string> VideoRecorder::open(const std::filesystem::path& path, int width,
                                                                              int height, double fps) {
    if (!(fps > 0.0 && fps <= 240.0)) return std::unexpected(path.string() + ": video frame rate must be in (0, 240] fps");
    std::unique_ptr<VideoRecorder> r(new VideoRecorder());
    r->impl_ = std::make_unique<Impl>();
    r->impl_->width = width;
    r->impl_->height = height;
    r->impl_->path = path.string();
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    const int fourcc = path.extension() == ".avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                                  : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    try {
        r->impl_->writer.open(path.string(), fourcc, fps, cv::Size(width, height));
    } catch (const cv::Exception& e) {
        return std::unexpected(path.string() + ": cannot open video for writing (" + e.what() + ")");
    }
    if (!r->impl_->writer.isOpened())
        return std::unexpected(path.string() + ": cannot open video for writing (expected .mp4 or .avi in a writable folder)");
    return r;
}

VideoRecorder::~VideoRecorder() {
    if (impl_) impl_->writer.release();
}

std::expected<void, std::string> VideoRecorder::write(const ImageData& frame) {
    if (frame.width != impl_->width || frame.height != impl_->height)
        return std::unexpected(impl_->path + ": frame size changed while recording");
    try {
        const cv::Mat rgba(frame.height, frame.width, CV_8UC4, const_cast<std::uint8_t*>(frame.rgba.data()));
        cv::cvtColor(rgba, impl_->bgr, cv::COLOR_RGBA2BGR);
        impl_->writer.write(impl_->bgr);
    } catch (const cv::Exception& e) {
        return std::unexpected(impl_->path + ": writing a frame failed (" + e.what() + ")");
    }
    ++frames_;
    return {};
}

}  // namespace hd
