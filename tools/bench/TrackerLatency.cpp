// tracker_latency: the paper's Table 1 for HandDrive's tracker. Tracking time per frame at
// 160x120, 320x240, 640x480 and 1280x720, in steady state (after the tracker has found the person),
// beside the paper's figures and beside one full-frame cv::cvtColor BGR->YCrCb of the same frames,
// measured in the same run. Frames come from the synthetic `steering` scenario, rendered up front.
// Then the face search while no face is in view (the cost the tracker pays every retry until a
// person sits down): the detector on a textured frame with no face, mean and worst per attempt.
//
//   tracker_latency [--frames 150] [--warmup 30] [--scenario steering] [--sleeve long]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/SyntheticDriver.h"
#include "tools/synth/ToolCli.h"
#include "tracker/FaceDetector.h"
#include "tracker/Tracker.h"

namespace {

using Clock = std::chrono::steady_clock;

double medianMs(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

struct Row {
    cv::Size size;
    double paperMs;
    double trackMs = 0, cvtMs = 0, coldMs = 0;
    double acquireMs = 0;  ///< the first frame of a fresh tracker: face detector, skin model, hand search
    int tracked = 0, frames = 0;
};

}  // namespace

int main(int argc, char** argv) {
    int frames = 150, warmup = 30;
    std::string scenario = "steering", sleeve = "long";
    CLI::App app{"Tracker latency per frame (the paper's Table 1) beside one full-frame cvtColor"};
    app.add_option("--frames", frames, "timed frames per size")->check(CLI::Range(10, 5000));
    app.add_option("--warmup", warmup, "untimed frames first (the tracker finds the person)")->check(CLI::Range(1, 1000));
    app.add_option("--scenario", scenario, "synthetic scenario");
    app.add_option("--sleeve", sleeve, "long (default), elbow, short or none (bare arms: the arm-end checks run)");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, "tracker_latency")) return *rc;
    const auto sl = hd::synth::parseSleeve(sleeve);
    if (!sl) return hd::tools::failWith("tracker_latency", sl.error());
    cv::setNumThreads(1);  // one core, like the paper's measurement and the figures in ENVIRONMENT.md
    std::vector<Row> rows = {{{160, 120}, 3.9}, {{320, 240}, 15.5}, {{640, 480}, 67.3}, {{1280, 720}, -1.0}};
    for (Row& row : rows) {
        hd::synth::SynthConfig cfg;
        cfg.scenario = scenario;
        cfg.width = row.size.width;
        cfg.height = row.size.height;
        cfg.frames = warmup + frames;
        cfg.noiseSigma = 2.0;
        cfg.sleeve = *sl;
        hd::synth::SyntheticDriver driver(cfg);
        if (!driver.ok()) {
            return hd::tools::failWith("tracker_latency", driver.error());
        }
        std::vector<cv::Mat> clip;
        std::vector<double> trackMs, coldMs, cvtMs;
        cv::Mat f;
        hd::MotionFrame truth;
        while (driver.next(f, truth)) clip.push_back(f.clone());
        // Warm: the frame arrives the way a capture delivers it, written into the same buffer just
        // before it is tracked. Cold: tracked straight from the pre-rendered clip (hundreds of MB),
        // so every sampled pixel is a cache and TLB miss. Both are reported.
        for (int pass = 0; pass < 2; ++pass) {
            const bool warm = pass == 0;
            hd::Tracker tracker;
            std::vector<double> ms;
            cv::Mat ycc, input;
            for (std::size_t i = 0; i < clip.size(); ++i) {
                const cv::Mat* frame = &clip[i];
                if (warm) {
                    clip[i].copyTo(input);
                    frame = &input;
                }
                const auto t0 = Clock::now();
                const hd::MotionFrame m = tracker.track(*frame, static_cast<std::int64_t>(i), static_cast<double>(i) / 30.0);
                const auto t1 = Clock::now();
                if (warm) cv::cvtColor(*frame, ycc, cv::COLOR_BGR2YCrCb);
                const auto t2 = Clock::now();
                if (static_cast<int>(i) < warmup) continue;
                ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
                if (!warm) continue;
                cvtMs.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
                ++row.frames;
                if (m[hd::PartId::RightHand].state == hd::TrackState::Tracking &&
                    m[hd::PartId::LeftHand].state == hd::TrackState::Tracking)
                    ++row.tracked;
            }
            (warm ? trackMs : coldMs) = ms;
        }
        // Acquisition, reported apart: it runs on the first frame and again only when a part is
        // lost (the face detector retries every detectorRetryFrames). A fresh tracker per sample.
        std::vector<double> acquireMs;
        for (int k = 0; k < 11; ++k) {
            hd::Tracker fresh;
            const cv::Mat& frame = clip[static_cast<std::size_t>(warmup + k) % clip.size()];
            const auto t0 = Clock::now();
            (void)fresh.track(frame, 0, 0.0);
            acquireMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        row.acquireMs = medianMs(acquireMs);
        row.coldMs = medianMs(coldMs);
        row.trackMs = medianMs(trackMs);
        row.cvtMs = medianMs(cvtMs);
    }
    std::printf("Tracking time per frame, median of %d steady-state frames (scenario %s, sleeve %s, one thread)\n",
                frames, scenario.c_str(), hd::synth::toString(*sl));
    std::printf("%-10s %9s %13s %18s %15s %15s %14s %11s\n", "frame", "paper ms", "HandDrive ms", "cvtColor YCrCb ms",
                "track/cvtColor", "cold-frame ms", "both hands ok", "acquire ms");
    for (const Row& r : rows) {
        char paper[32];
        if (r.paperMs > 0)
            std::snprintf(paper, sizeof paper, "%.1f", r.paperMs);
        else
            std::snprintf(paper, sizeof paper, "-");
        std::printf("%4dx%-5d %9s %13.4f %18.4f %15.2f %15.4f %9d/%d %11.3f\n", r.size.width, r.size.height, paper,
                    r.trackMs, r.cvtMs, r.cvtMs > 0 ? r.trackMs / r.cvtMs : 0.0, r.coldMs, r.tracked, r.frames, r.acquireMs);
    }
    const double ratio = rows[1].trackMs > 0 ? rows[3].trackMs / rows[1].trackMs : 0.0;
    std::printf("1280x720 / 320x240 tracking time: %.2f (goal <= 1.5); cold frames: %.2f\n", ratio,
                rows[1].coldMs > 0 ? rows[3].coldMs / rows[1].coldMs : 0.0);
    std::printf("640x480 tracking / one full-frame cvtColor: %.2f (goal <= 1.0)\n",
                rows[2].cvtMs > 0 ? rows[2].trackMs / rows[2].cvtMs : 0.0);
    std::printf("acquire ms: the first frame of a fresh tracker (median of 11), which runs again only while a part is lost\n");

    // No face in view: every retry scans the reduced frame; three in four also scan for small
    // faces on the full frame, upright, turned one way or turned the other. A blurred random
    // texture (fixed seed) keeps the cascades busy, as a cluttered room does.
    std::printf("\nFace search with no face in view (blurred random texture; a retry every detectorRetryFrames)\n");
    std::printf("%-10s %10s %10s %9s\n", "frame", "mean ms", "worst ms", "attempts");
    for (const cv::Size size : {cv::Size(320, 240), cv::Size(640, 480), cv::Size(1280, 720)}) {
        cv::Mat texture(size, CV_8UC3);
        cv::RNG rng(7);
        rng.fill(texture, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.5);
        hd::FaceDetector detector("", hd::TrackerSettings{}.detectorWidth);
        if (!detector.available()) {
            std::printf("%s\n", detector.message().c_str());
            break;
        }
        std::vector<double> ms;
        int found = 0;
        for (int k = 0; k < 8; ++k) {
            const auto t0 = Clock::now();
            found += detector.detect(texture).has_value() ? 1 : 0;
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        double sum = 0.0;
        for (double v : ms) sum += v;
        std::printf("%4dx%-5d %10.2f %10.2f %6zu%s\n", size.width, size.height, sum / static_cast<double>(ms.size()),
                    *std::max_element(ms.begin(), ms.end()), ms.size(), found ? " (a face was reported!)" : "");
    }
    return 0;
}
