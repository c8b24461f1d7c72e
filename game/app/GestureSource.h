#pragma once
// GestureSource: where the driver's frames come from, for `--input`, and what the tracker makes of
// them: `camera:N` (a webcam), `camera` (the first webcam that opens), a video FILE, or `demo` (the
// DemoDriver, a synthetic person driving). Each frame is tracked (hd::Tracker) as it is taken.
// `osc:PORT` (another HandDrive or any OSC tool over the network) is parsed here too, but has no
// frames: app/NetworkDrive drives from it instead.
//
// The frame's timestamp is its source's: index / fps for files and the demo, the capture time for
// cameras. Nothing here reads a clock except a camera's own driver.

#include <cstdint>
#include <expected>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "app/DemoDriver.h"
#include "sim/Simulation.h"
#include "tracker/FrameSource.h"
#include "tracker/MotionFrame.h"
#include "tracker/Tracker.h"

namespace hd {

struct InputSpec {
    enum class Kind { Demo, File, Camera, Osc };
    Kind kind = Kind::Demo;
    std::string path;     ///< File: the video
    int cameraIndex = -1; ///< Camera: N, or -1 for the first that opens
    int oscPort = 0;      ///< Osc: the UDP port to listen on, 1..65535
    /// "demo", "camera", "camera:N", "osc:PORT" or a path. One-line error for "camera:x",
    /// "osc:x" and an empty spec.
    static std::expected<InputSpec, std::string> parse(const std::string& text);
    /// Live inputs (a camera, the network) run in real time; files and the demo run in simulated
    /// time, deterministically.
    bool live() const { return kind == Kind::Camera || kind == Kind::Osc; }
};

/// The first webcam that opens (camera:0 .. camera:9), frames resized to `size` if given; the
/// error says which were tried.
std::expected<std::unique_ptr<FrameSource>, std::string> openFirstCamera(std::optional<cv::Size> size = {});

struct GestureSourceSettings {
    std::optional<cv::Size> size;  ///< resize camera and file frames to this
    bool mirrored = false;         ///< the camera image is a selfie view
    DemoDriverSettings demo;       ///< for `demo`
};

/// One frame as taken, before tracking.
struct CapturedFrame {
    cv::Mat image;           ///< 8-bit BGR
    std::int64_t index = 0;  ///< from 0
    double timeS = 0.0;      ///< the frame's timestamp, s
};

/// One tracked frame.
struct TrackedFrame {
    cv::Mat image;          ///< 8-bit BGR, as captured
    MotionFrame motion;     ///< what the tracker saw
    double trackMs = 0.0;   ///< wall time the tracker took, ms (for the latency overlay only)
};

class GestureSource {
public:
    /// Opens the input; the error is one line naming the input and what was expected.
    /// `sim` is needed by `demo` (its person watches the car).
    static std::expected<std::unique_ptr<GestureSource>, std::string> open(const InputSpec& spec, const Simulation& sim,
                                                                            const GestureSourceSettings& settings);

    /// Timestamp of the next frame, s, if known before taking it (files, the demo).
    std::optional<double> nextFrameTimeS() const;
    /// Takes and tracks the next frame. std::nullopt when the input has ended; `endMessage()` then
    /// says why in one line ("the video ended after N frames", a read error, a camera that went away).
    std::optional<TrackedFrame> next(const Simulation& sim);
    /// The same from a copy of the car's state (for threads that do not own the simulation).
    std::optional<TrackedFrame> next(const CarState& car, const TrackProjection& where);
    /// next() in two halves, for a capture thread and a tracking thread: take a frame (the source
    /// and the demo are only touched here) ...
    std::optional<CapturedFrame> capture(const CarState& car, const TrackProjection& where);
    /// ... and track it (the tracker is only touched here).
    TrackedFrame track(CapturedFrame frame);
    const std::string& endMessage() const { return endMessage_; }
    const InputSpec& spec() const { return spec_; }
    /// Frames per second of the source.
    double fps() const;
    Tracker& tracker() { return *tracker_; }
    /// The demo driver of a `demo` input (null for cameras and files).
    const DemoDriver* demo() const { return demo_.get(); }

private:
    GestureSource() = default;
    InputSpec spec_;
    std::unique_ptr<FrameSource> frames_;
    std::unique_ptr<DemoDriver> demo_;
    std::unique_ptr<Tracker> tracker_;
    std::int64_t index_ = 0;
    std::optional<SourceFrame> peeked_;
    std::string endMessage_;
};

}  // namespace hd
