#include "app/GestureSource.h"

#include <chrono>
#include <cstdlib>

namespace hd {

std::expected<InputSpec, std::string> InputSpec::parse(const std::string& text) {
    InputSpec s;
    if (text.empty()) return std::unexpected(std::string("--input: expected demo, camera, camera:N, osc:PORT or a video file"));
    if (text == "demo") return s;
    if (text == "camera") {
        s.kind = Kind::Camera;
        return s;
    }
    if (text.rfind("camera:", 0) == 0) {
        const std::string n = text.substr(7);
        char* end = nullptr;
        const long v = std::strtol(n.c_str(), &end, 10);
        if (n.empty() || end != n.c_str() + n.size() || v < 0 || v > 63)
            return std::unexpected("--input '" + text + "': expected camera:N with N a camera number 0..63");
        s.kind = Kind::Camera;
        s.cameraIndex = static_cast<int>(v);
        return s;
    }
    if (text.rfind("osc:", 0) == 0) {
        const std::string n = text.substr(4);
        char* end = nullptr;
        const long v = std::strtol(n.c_str(), &end, 10);
        if (n.empty() || end != n.c_str() + n.size() || v < 1 || v > 65535)
            return std::unexpected("--input '" + text + "': expected osc:PORT with PORT a UDP port 1..65535");
        s.kind = Kind::Osc;
        s.oscPort = static_cast<int>(v);
        return s;
    }
    s.kind = Kind::File;
    s.path = text;
    return s;
}

std::expected<std::unique_ptr<FrameSource>, std::string> openFirstCamera(std::optional<cv::Size> size) {
    for (int i = 0; i < 10; ++i)
        if (auto f = FrameSource::open("camera:" + std::to_string(i), size)) return f;
    return std::unexpected(std::string("no webcam opens (tried camera:0 .. camera:9)"));
}

std::expected<std::unique_ptr<GestureSource>, std::string> GestureSource::open(const InputSpec& spec, const Simulation& sim,
                                                                                const GestureSourceSettings& settings) {
    if (spec.kind == InputSpec::Kind::Osc)
        return std::unexpected("--input osc:" + std::to_string(spec.oscPort) + ": the network has no frames to track (expected a camera, a video file or demo here)");
    std::unique_ptr<GestureSource> g(new GestureSource());
    g->spec_ = spec;
    TrackerSettings ts;
    ts.mirrored = settings.mirrored;
    if (spec.kind == InputSpec::Kind::Demo) {
        auto demo = DemoDriver::create(sim, settings.demo);
        if (!demo) return std::unexpected(demo.error());
        g->demo_ = std::move(*demo);
        ts.mirrored = false;  // the generator's camera is not mirrored
    } else if (spec.kind == InputSpec::Kind::File) {
        // FFmpeg's decoder prints its own lines for a damaged file ("[mjpeg @ 0x...] overread 8"),
        // before and besides the one line that says how the drive ended. Quiet unless the user
        // asked for them (the variable is OpenCV's; it is read when FFmpeg is first used).
        ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
        auto f = FrameSource::open(spec.path, settings.size);
        if (!f) return std::unexpected("--input: " + f.error());
        g->frames_ = std::move(*f);
    } else if (spec.cameraIndex >= 0) {
        auto f = FrameSource::open("camera:" + std::to_string(spec.cameraIndex), settings.size);
        if (!f) return std::unexpected("--input: " + f.error());
        g->frames_ = std::move(*f);
    } else {
        auto f = openFirstCamera(settings.size);
        if (!f) return std::unexpected("--input camera: " + f.error());
        g->frames_ = std::move(*f);
    }
    g->tracker_ = std::make_unique<Tracker>(ts);
    return g;
}

double GestureSource::fps() const { return demo_ ? demo_->settings().fps : frames_->fps(); }

std::optional<double> GestureSource::nextFrameTimeS() const {
    if (demo_) return static_cast<double>(index_) / demo_->settings().fps;
    if (spec_.kind == InputSpec::Kind::File) return static_cast<double>(index_) / frames_->fps();
    return std::nullopt;
}

std::optional<TrackedFrame> GestureSource::next(const Simulation& sim) { return next(sim.car(), sim.trackStatus().projection); }

std::optional<TrackedFrame> GestureSource::next(const CarState& car, const TrackProjection& where) {
    auto f = capture(car, where);
    if (!f) return std::nullopt;
    return track(std::move(*f));
}

std::optional<CapturedFrame> GestureSource::capture(const CarState& car, const TrackProjection& where) {
    CapturedFrame out;
    out.index = index_;
    if (demo_) {
        MotionFrame truth;
        if (!demo_->frame(car, where, index_, out.image, truth)) {
            endMessage_ = "demo driver: the clip ended after " + std::to_string(index_) + " frames";
            return std::nullopt;
        }
        out.timeS = static_cast<double>(index_) / demo_->settings().fps;
    } else {
        auto f = frames_->next();
        if (!f) {
            const std::string frames = std::to_string(index_) + (index_ == 1 ? " frame" : " frames");
            endMessage_ = frames_->error().empty() ? frames_->name() + ": the video ended after " + frames : frames_->error();
            return std::nullopt;
        }
        out.image = std::move(f->image);
        out.index = f->index;
        // Files are timed by their frame rate (deterministic); cameras by their capture clock.
        out.timeS = spec_.kind == InputSpec::Kind::File ? static_cast<double>(f->index) / frames_->fps() : f->timeS;
    }
    ++index_;
    return out;
}

TrackedFrame GestureSource::track(CapturedFrame frame) {
    TrackedFrame out;
    const auto t0 = std::chrono::steady_clock::now();
    out.motion = tracker_->track(frame.image, frame.index, frame.timeS);
    out.trackMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.image = std::move(frame.image);
    return out;
}

}  // namespace hd
