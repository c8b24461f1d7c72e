#pragma once
// FrameSource: frames from a video file or a camera ("camera:N"), optionally resized to a fixed
// size. Opening and reading never throw; failures come back as one line naming the source.

#include <cstdint>
#include <expected>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace hd {

/// Parses "WxH" (e.g. "640x480"); both sides 16..8192. The error names the text and what was expected.
std::expected<cv::Size, std::string> parseFrameSize(const std::string& text);

/// One frame with its timestamp.
struct SourceFrame {
    cv::Mat image;          ///< 8-bit BGR
    std::int64_t index = 0; ///< from 0
    double timeS = 0.0;     ///< seconds: frame index / fps for files; the capture's position for cameras
};

class FrameSource {
public:
    /// `spec`: a video file path or "camera:N" (N >= 0). `size`: resize every frame to it (optional).
    static std::expected<std::unique_ptr<FrameSource>, std::string> open(const std::string& spec,
                                                                          std::optional<cv::Size> size = {});
    ~FrameSource();
    FrameSource(const FrameSource&) = delete;
    FrameSource& operator=(const FrameSource&) = delete;

    /// The next frame; std::nullopt at the end of the video. When reading fails before the end
    /// (a corrupt file, a camera that went away) `error()` says so in one line.
    std::optional<SourceFrame> next();
    const std::string& error() const { return error_; }
    /// Frames per second the source reports (30 when it reports nothing usable).
    double fps() const { return fps_; }
    const std::string& name() const { return name_; }

private:
    FrameSource() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string name_;
    std::string error_;
    double fps_ = 30.0;
    std::optional<cv::Size> size_;
    std::int64_t index_ = 0;
    bool camera_ = false;
    std::optional<SourceFrame> pending_;  ///< the first frame, read by open() to validate the source
};

}  // namespace hd
