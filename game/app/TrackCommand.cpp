// handdrive track --input VIDEO|camera:N [--size WxH] --csv out.csv [--overlay out.mp4] [--mirrored]
//                 [--osc HOST:PORT]
//
// Every failure is one line on stderr naming the input, the file or the option, and a non-zero
// exit status: 2 for bad arguments or an input that cannot be opened, 1 when reading stopped
// early (a corrupt video, a camera that went away) after the frames read so far were written.

#include "app/TrackCommand.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "app/NetworkDrive.h"
#include "tracker/FrameSource.h"
#include "tracker/MotionCsv.h"
#include "tracker/Tracker.h"
#include "tracker/TrackerOverlay.h"

namespace hd {

namespace {

struct TrackOptions {
    std::string input;
    std::string size;
    std::string csv;
    std::string overlay;
    bool mirrored = false;
    long long maxFrames = 0;
    std::string osc;  ///< HOST:PORT to send each frame's bundle to; empty = none
};

int runTrack(const TrackOptions& o) {
    std::optional<cv::Size> size;
    if (!o.size.empty()) {
        auto parsed = hd::parseFrameSize(o.size);
        if (!parsed) {
            std::cerr << "handdrive track: " << parsed.error() << '\n';
            return 2;
        }
        size = *parsed;
    }
    auto source = hd::FrameSource::open(o.input, size);
    if (!source) {
        std::cerr << "handdrive track: " << source.error() << '\n';
        return 2;
    }
    auto sender = openOscSender(o.osc);
    if (!sender) {
        std::cerr << "handdrive track: " << sender.error() << '\n';
        return 2;
    }
    if (*sender) std::cerr << "handdrive track: OSC: sending each frame to " << (*sender)->destination() << '\n';
    std::ofstream csv(o.csv);
    if (!csv) {
        std::cerr << "handdrive track: cannot write --csv '" << o.csv << "' (expected a writable file path)\n";
        return 2;
    }
    hd::writeMotionCsvHeader(csv);
    hd::TrackerSettings settings;
    settings.mirrored = o.mirrored;
    hd::Tracker tracker(settings);
    std::cerr << tracker.faceDetectorMessage() << '\n';
    cv::VideoWriter overlay;
    long long frames = 0;
    double trackS = 0.0;
    int presses = 0, releases = 0;
    while (auto f = (*source)->next()) {
        const auto t0 = std::chrono::steady_clock::now();
        const hd::MotionFrame m = tracker.track(f->image, f->index, f->timeS);
        trackS += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const hd::ShapeEvent& e : tracker.shapeEvents()) (e.kind == hd::ShapeEvent::Kind::Press ? presses : releases)++;
        hd::writeMotionCsvRows(csv, m);
        if (*sender) {
            hd::OscFrame frame;
            frame.motion = m;
            frame.imageWidth = f->image.cols;
            frame.imageHeight = f->image.rows;
            std::vector<hd::OscShapeEvent> shapes;
            for (const hd::ShapeEvent& e : tracker.shapeEvents()) shapes.push_back({e.hand, e.kind == hd::ShapeEvent::Kind::Press, 0});
            (*sender)->sendFrame(frame, shapes);
        }
        if (!o.overlay.empty()) {
            if (!overlay.isOpened()) {
                const int fourcc = o.overlay.size() >= 4 && o.overlay.substr(o.overlay.size() - 4) == ".avi"
                                       ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                       : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
                try {
                    overlay.open(o.overlay, fourcc, (*source)->fps(), f->image.size());
                } catch (const cv::Exception&) {
                }
                if (!overlay.isOpened()) {
                    std::cerr << "handdrive track: cannot write --overlay '" << o.overlay
                              << "' (expected a writable .mp4 or .avi path)\n";
                    return 2;
                }
            }
            cv::Mat canvas = f->image.clone();
            hd::drawTrackerOverlay(canvas, m);
            overlay.write(canvas);
        }
        ++frames;
        if (o.maxFrames > 0 && frames >= o.maxFrames) break;
    }
    csv.flush();
    if (!csv) {
        std::cerr << "handdrive track: writing --csv '" << o.csv << "' failed\n";
        return 1;
    }
    std::fprintf(stderr, "handdrive track: %lld frames from %s, %.3f ms tracking per frame, %d presses, %d releases -> %s\n",
                 frames, o.input.c_str(), frames ? 1000.0 * trackS / static_cast<double>(frames) : 0.0, presses, releases,
                 o.csv.c_str());
    if (!(*source)->error().empty()) {
        std::cerr << "handdrive track: " << (*source)->error() << '\n';
        return 1;
    }
    return 0;
}

}  // namespace

void addTrackCommand(CLI::App& app) {
    auto opts = std::make_shared<TrackOptions>();
    CLI::App* cmd = app.add_subcommand("track", "track hands and face in a video or camera; write MotionCsv");
    cmd->add_option("--input", opts->input, "video file or camera:N")->required();
    cmd->add_option("--size", opts->size, "resize every frame to WxH first, e.g. 640x480");
    cmd->add_option("--csv", opts->csv, "output CSV (frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg)")
        ->required();
    cmd->add_option("--overlay", opts->overlay, "also write a video with parts, rings and chains drawn (.mp4 or .avi)");
    cmd->add_flag("--mirrored", opts->mirrored, "the camera image is mirrored (selfie view)");
    cmd->add_option("--max-frames", opts->maxFrames, "stop after this many frames (0 = all)");
    cmd->add_option("--osc", opts->osc, "also send each frame's OSC bundle to HOST:PORT (README 'OSC address space v1')");
    cmd->callback([opts]() {
        const int rc = runTrack(*opts);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace hd
