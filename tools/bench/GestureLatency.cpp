// gesture_latency: capture-to-controls latency through the real LivePipeline (issue 8). A 640x480,
// 30 fps video of the synthetic `drive` scenario is written first (MJPG, as many webcams deliver),
// then played through the pipeline's capture, tracking and 240 Hz simulation threads in real time,
// with the whole process pinned to CPU 0. For every frame the pipeline applied, the simulation
// thread reports capture, tracked and applied time points (LivePipelineSettings::onApplied).
// Figures are in ms and as a fraction of one 30 fps frame interval (33.3 ms), beside one
// full-frame cv::cvtColor BGR->YCrCb measured in the same run on the same core (timings on a
// shared machine are noisy: ratios to an in-run baseline are what the project reports).
// Goal: capture -> applied p95 under 0.25 of a frame.
//
// With --source demo the demo driver (`--input demo`, a synthetic person watching the car) renders
// 640x480 frames in the capture thread instead; the video is closer to a camera (a decoded frame
// arrives, nothing is rendered on the core), so it is the default.
//
//   gesture_latency [--seconds 20] [--warmup 1] [--cpu 0] [--source file|demo] [--scenario drive] [--keep-video PATH]

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/DriveSession.h"
#include "app/GestureSource.h"
#include "app/LivePipeline.h"
#include "synth/SyntheticDriver.h"
#include "tools/synth/ToolCli.h"

#ifndef HANDDRIVE_DATA_DIR
#define HANDDRIVE_DATA_DIR "."
#endif

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFps = 30.0;
constexpr double kFrameMs = 1000.0 / kFps;
constexpr int kWidth = 640, kHeight = 480;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

/// Nearest-rank percentile (p in 0..1) of unsorted values; 0 for none.
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

/// Writes `frames` frames of the scenario as MJPG; the error names the file or the scenario.
std::string writeVideo(const std::filesystem::path& path, const std::string& scenario, std::int64_t frames) {
    hd::synth::SynthConfig cfg;
    cfg.scenario = scenario;
    cfg.width = kWidth;
    cfg.height = kHeight;
    cfg.fps = kFps;
    cfg.frames = frames;
    cfg.noiseSigma = 2.0;  // a little sensor noise, as a webcam has
    hd::synth::SyntheticDriver driver(cfg);
    if (!driver.ok()) return driver.error();
    cv::VideoWriter out(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kFps, cv::Size(kWidth, kHeight));
    if (!out.isOpened()) return path.string() + ": cannot write an MJPG video";
    cv::Mat frame;
    hd::MotionFrame truth;
    while (driver.next(frame, truth)) out.write(frame);
    return {};
}

/// Median of `reps` BGR->YCrCb conversions of one 640x480 frame, ms (after a few untimed ones).
double cvtColorMs(const cv::Mat& frame, int reps) {
    cv::Mat ycc;
    for (int i = 0; i < 10; ++i) cv::cvtColor(frame, ycc, cv::COLOR_BGR2YCrCb);
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        const auto t0 = Clock::now();
        cv::cvtColor(frame, ycc, cv::COLOR_BGR2YCrCb);
        t.push_back(ms(t0, Clock::now()));
    }
    return percentile(t, 0.5);
}

}  // namespace

int main(int argc, char** argv) {
    double seconds = 20.0, warmupS = 1.0;
    int cpu = 0;
    std::string scenario = "drive", keepVideo, sourceKind = "file";
    CLI::App app{"Capture-to-controls latency through the live pipeline, 640x480 at 30 fps on one core"};
    app.add_option("--seconds", seconds, "how long the live drive runs, s")->check(CLI::Range(2.0, 600.0));
    app.add_option("--warmup", warmupS, "frames captured in the first this many seconds are not counted (the tracker finds the person), s")
        ->check(CLI::Range(0.0, 10.0));
    app.add_option("--cpu", cpu, "the one CPU the whole process runs on")->check(CLI::Range(0, 1023));
    app.add_option("--source", sourceKind, "file: a video of the scenario; demo: the demo driver at 640x480")
        ->check(CLI::IsMember({"file", "demo"}));
    app.add_option("--scenario", scenario, "synthetic scenario of the video");
    app.add_option("--keep-video", keepVideo, "write the video here and keep it (default: a temporary file, removed)");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, "gesture_latency")) return *rc;

    // One core for everything, before any thread starts (threads inherit the mask): the capture,
    // tracking and simulation threads then share it, as on the paper's single-core machine.
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0)
        return hd::tools::failWith("gesture_latency", "--cpu " + std::to_string(cpu) + ": sched_setaffinity failed (no such CPU?)");
    cv::setNumThreads(1);

    const std::filesystem::path video = keepVideo.empty()
                                            ? std::filesystem::temp_directory_path() /
                                                  ("handdrive_gesture_latency_" + std::to_string(::getpid()) + ".avi")
                                            : std::filesystem::path(keepVideo);
    const auto frames = static_cast<std::int64_t>(std::ceil((seconds + 1.0) * kFps));  // outlasts the drive
    const bool demo = sourceKind == "demo";  // then the video holds only the baseline's frame
    if (const std::string e = writeVideo(video, scenario, demo ? 1 : frames); !e.empty()) return hd::tools::failWith("gesture_latency", e);
    struct RemoveVideo {
        std::filesystem::path path;
        ~RemoveVideo() {
            std::error_code ec;
            if (!path.empty()) std::filesystem::remove(path, ec);
        }
    } removeVideo{keepVideo.empty() ? video : std::filesystem::path()};

    // The baseline, on the same core, from a frame of the same video.
    cv::Mat sample;
    {
        cv::VideoCapture cap(video.string());
        if (!cap.read(sample) || sample.size() != cv::Size(kWidth, kHeight))
            return hd::tools::failWith("gesture_latency", video.string() + ": cannot read back a 640x480 frame");
    }
    const double cvtBeforeMs = cvtColorMs(sample, 300);

    hd::DriveOptions o;
    o.dataDir = HANDDRIVE_DATA_DIR;
    o.durationS = 3600.0;
    auto session = hd::DriveSession::create(o);
    if (!session) return hd::tools::failWith("gesture_latency", session.error());
    hd::DriveSession& s = **session;
    hd::InputSpec spec;  // the demo by default
    if (!demo) {
        spec.kind = hd::InputSpec::Kind::File;
        spec.path = video.string();
    }
    hd::GestureSourceSettings gs;
    gs.demo.width = kWidth;
    gs.demo.height = kHeight;
    gs.demo.fps = kFps;
    gs.demo.durationS = seconds + 5.0;
    auto source = hd::GestureSource::open(spec, s.simulation(), gs);
    if (!source) return hd::tools::failWith("gesture_latency", source.error());

    std::mutex mutex;
    std::vector<hd::LatencySample> samples;
    samples.reserve(static_cast<std::size_t>(frames) + 64);
    hd::LivePipelineSettings ls;
    ls.onApplied = [&](const hd::LatencySample& l) {
        if (!l.fromFrame) return;
        std::lock_guard lock(mutex);
        samples.push_back(l);
    };
    hd::LivePipeline pipeline(std::move(*source), s.simulation(), ls, [&s](const hd::Controls& c) { s.step(c); });
    const auto start = Clock::now();
    pipeline.start();
    // The main thread does what the window would: looks at the newest gestures now and then (here
    // to check that the tracker is following both hands, so the timings are of real tracking).
    const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    int looked = 0, bothHands = 0;
    while (Clock::now() + std::chrono::milliseconds(100) < end) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        const auto g = pipeline.latestGesture();
        if (!g || !g->fromFrame || ms(start, g->capturedAt) < 1000.0 * warmupS) continue;
        ++looked;
        if (g->motion[hd::PartId::RightHand].state == hd::TrackState::Tracking &&
            g->motion[hd::PartId::LeftHand].state == hd::TrackState::Tracking)
            ++bothHands;
    }
    std::this_thread::sleep_until(end);
    pipeline.stop();
    const double ranS = std::chrono::duration<double>(Clock::now() - start).count();
    const hd::LiveLatency totals = pipeline.latency();
    const std::string ended = pipeline.inputMessage();
    const double cvtAfterMs = cvtColorMs(sample, 300);
    const double cvtMs = 0.5 * (cvtBeforeMs + cvtAfterMs);

    std::vector<double> trackMs, toGestures, untracked, toApplied, total;
    std::int64_t applied = 0;
    for (const hd::LatencySample& l : samples) {
        ++applied;
        if (ms(start, l.capturedAt) < 1000.0 * warmupS) continue;
        trackMs.push_back(l.trackMs);
        toGestures.push_back(ms(l.capturedAt, l.trackedAt));
        untracked.push_back(ms(l.capturedAt, l.trackedAt) - l.trackMs);
        toApplied.push_back(ms(l.trackedAt, l.appliedAt));
        total.push_back(ms(l.capturedAt, l.appliedAt));
    }

    const std::string what = demo ? "the demo driver rendering" : "MJPG video (scenario " + scenario + ")";
    std::printf("Capture -> controls latency through the LivePipeline: %dx%d %s at %.0f fps, %.1f s live,\n"
                "whole process pinned to CPU %d (one core: capture, tracking and the 240 Hz simulation share it), OpenCV 1 thread\n",
                kWidth, kHeight, what.c_str(), kFps, ranS, cpu);
    std::printf("frames: %lld captured, %lld tracked, %lld dropped (taken but never tracked), %lld applied; %zu timed (after %.1f s warm-up)\n",
                static_cast<long long>(totals.framesCaptured), static_cast<long long>(totals.framesTracked),
                static_cast<long long>(totals.framesCaptured - totals.framesTracked), static_cast<long long>(applied), total.size(),
                warmupS);
    std::printf("both hands tracked in %d of %d gesture samples looked at (every 100 ms, after the warm-up)\n", bothHands, looked);
    if (!ended.empty()) std::printf("note: the source ended during the run: %s\n", ended.c_str());
    std::printf("%-34s %10s %10s %14s %14s %14s\n", "stage", "median ms", "p95 ms", "median/frame", "p95/frame", "median/cvtColor");
    const auto row = [&](const char* name, const std::vector<double>& v) {
        const double med = percentile(v, 0.5), p95 = percentile(v, 0.95);
        std::printf("%-34s %10.3f %10.3f %14.3f %14.3f %14.1f\n", name, med, p95, med / kFrameMs, p95 / kFrameMs,
                    cvtMs > 0 ? med / cvtMs : 0.0);
    };
    row("(a) tracker", trackMs);
    row("(b) capture -> gestures", toGestures);
    row("    (b) less (a): waiting, gestures", untracked);
    row("(c) gestures -> applied", toApplied);
    row("(d) capture -> applied", total);
    std::printf("(c) includes waiting for the next 240 Hz simulation tick: up to %.2f ms, %.3f frame\n", 1000.0 / 240.0,
                (1000.0 / 240.0) / kFrameMs);
    std::printf("baseline: one cvtColor BGR->YCrCb of a 640x480 frame on the same core: %.4f ms (before %.4f, after %.4f; median of 300 each)\n",
                cvtMs, cvtBeforeMs, cvtAfterMs);
    // A video's frame clock and the tick clock are locked (30 fps = 240 Hz / 8), so within one run
    // (c) sits near one phase of the tick, different from run to run; a camera's clock drifts
    // against the ticks and spreads (c) over the whole tick. The bound below takes the worst phase.
    std::printf("capture -> applied with the worst tick phase, (b) p95 + one tick: %.3f ms, %.3f frame\n",
                percentile(toGestures, 0.95) + 1000.0 / 240.0, (percentile(toGestures, 0.95) + 1000.0 / 240.0) / kFrameMs);
    const double p95 = percentile(total, 0.95);
    const bool ok = !total.empty() && p95 < 0.25 * kFrameMs;
    std::printf("capture -> applied p95 < 0.25 frame (%.2f ms): %.3f frame: %s\n", 0.25 * kFrameMs, p95 / kFrameMs, ok ? "ok" : "MISSED");
    return 0;
}
