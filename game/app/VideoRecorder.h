#pragma once
// VideoRecorder: rendered frames -> an .mp4 (or .avi) file through OpenCV's videoio. Lives in the app
// layer because the renderer does not link OpenCV. Frame rate is in simulated time: the caller
// renders one frame per 1/fps simulated seconds, whatever the wall clock says.

#include <expected>
#include <filesystem>
#include <memory>
#include <string>

#include "render/ModelData.h"

namespace hd {

class VideoRecorder {
public:
    /// Opens `path` for width x height frames at `fps`. .mp4 uses mp4v, .avi MJPG. One-line error.
    static std::expected<std::unique_ptr<VideoRecorder>, std::string> open(const std::filesystem::path& path, int width,
                                                                          int height, double fps);
    ~VideoRecorder();
    /// Appends one RGBA frame (top row first) of the opened size.
    std::expected<void, std::string> write(const ImageData& frame);
    int framesWritten() const { return frames_; }

private:
    VideoRecorder() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int frames_ = 0;
};

}  // namespace hd
