#include "app/ReplayCommand.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "app/DriveSession.h"
#include "app/GameLoop.h"
#include "app/MotionRecording.h"
#include "app/ReplayCursor.h"
#include "common/TextFile.h"

#ifndef HANDDRIVE_DATA_DIR
#define HANDDRIVE_DATA_DIR "."
#endif

namespace hd {

namespace {

struct ReplayArgs {
    std::string file;
    bool headless = false;
    std::string telemetry;
    double telemetryIntervalS = 0.0;
    std::string dataDir = HANDDRIVE_DATA_DIR;
    std::string record;
    std::vector<std::string> screenshots;
    double fps = 30.0;
    int width = 1280;
    int height = 720;
    std::string camera = "chase";
    std::string peerReplay;
    int maxFrames = 0;
};

int runReplay(const ReplayArgs& a) {
    auto text = readTextFile(a.file, "cannot open the motion recording");
    if (!text) {
        std::fprintf(stderr, "replay: %s\n", text.error().c_str());
        return 2;
    }
    std::string error;
    const auto recording = parseMotionRecording(*text, a.file, &error);
    if (!recording) {
        std::fprintf(stderr, "replay: %s\n", error.c_str());
        return 2;
    }
    const MotionRecording& r = *recording;
    DriveOptions o;
    o.dataDir = a.dataDir;
    o.track = r.header.track;
    if (!r.header.car.empty()) o.car = r.header.car;
    o.tickRateHz = r.header.tickRateHz;
    if (!a.telemetry.empty()) o.telemetry = a.telemetry;
    o.telemetryIntervalS = a.telemetryIntervalS;
    auto session = DriveSession::create(o);
    if (!session) {
        std::fprintf(stderr, "replay: %s\n", session.error().c_str());
        return 1;
    }
    DriveSession& s = **session;
    ReplayCursor cursor(r, s);

    GameOptions g;
    g.dataDir = a.dataDir;
    g.trackName = r.header.track;
    g.width = a.width;
    g.height = a.height;
    g.videoFps = a.fps;
    g.maxFrames = a.maxFrames;
    g.camera = a.camera == "cockpit" ? CameraMode::Cockpit : a.camera == "orbit" ? CameraMode::Orbit : CameraMode::Chase;
    for (const auto& spec : a.screenshots) {
        auto shot = parseScreenshotSpec(spec);
        if (!shot) {
            std::fprintf(stderr, "replay: %s\n", shot.error().c_str());
            return 2;
        }
        g.screenshots.push_back(*shot);
    }
    if (!a.record.empty()) g.video = a.record;
    if (!a.peerReplay.empty()) {
        auto peer = loadPeerReplay(a.peerReplay, a.dataDir);
        if (!peer) {
            std::fprintf(stderr, "replay: --peer-replay: %s\n", peer.error().c_str());
            return 2;
        }
        g.peerReplay = std::move(*peer);
    }
    const bool rendered = !g.screenshots.empty() || g.video;
    const bool window = !a.headless && !rendered && std::getenv("DISPLAY");

    const auto planner = [&cursor](const Simulation&) { return cursor.next(); };
    const auto tick = [&s](const Controls& c) { s.step(c); };
    const auto finished = [&cursor] { return cursor.finished(); };
    FrameExtras extras;
    const double totalS = static_cast<double>(r.playableTicks) / r.header.tickRateHz;
    extras.message = [&] {
        char buf[160];
        std::snprintf(buf, sizeof buf, "replay %.1f / %.1f s%s", s.simulation().time(), totalS, cursor.finished() ? " (ended)" : "");
        return std::string(buf);
    };
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (window) rc = runWindowedGame(g, s.simulation(), planner, tick, finished, extras);
    else if (rendered) rc = runRenderedDrive(g, s.simulation(), planner, tick, finished, extras);
    else
        while (!finished()) tick(planner(s.simulation()));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("replay: %s: %llu ticks, %zu motion frames, %zu controls records (%s drive from %s)\n", a.file.c_str(),
                static_cast<unsigned long long>(s.simulation().tick()), r.motion.size(), r.controls.size(), r.header.mode.c_str(),
                r.header.input.empty() ? "?" : r.header.input.c_str());
    std::fputs(driveSummary(s, wall).c_str(), stdout);
    if (g.peerReplay) std::printf("replay: %s\n", peerSummaryLine(g.peerReplay, s.simulation()).c_str());
    std::fflush(stdout);
    if (!r.damage.empty()) std::fprintf(stderr, "replay: %s\n", damageMessage(r, a.file).c_str());
    return rc;
}

}  // namespace

void addReplayCommand(CLI::App& app) {
    auto a = std::make_shared<ReplayArgs>();
    CLI::App* cmd = app.add_subcommand("replay", "Play a motion recording (--record-motion) back into the simulation, byte for byte: headless, rendered or in a window");
    cmd->add_option("file", a->file, "The recording (MOTION_RECORDING.md)")->required();
    cmd->add_flag("--headless", a->headless, "No window: as fast as possible (rendered offscreen with --record / --screenshot)");
    cmd->add_option("--telemetry", a->telemetry, "Write telemetry CSV here (the same bytes as the recorded drive's)");
    cmd->add_option("--telemetry-interval", a->telemetryIntervalS, "Seconds between telemetry rows (0 = every tick)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--data-dir", a->dataDir, "Folder that holds assets/ and shaders/")->capture_default_str();
    cmd->add_option("--record", a->record, "Write a video (.mp4 or .avi) of the replay, frame rate in simulated time");
    cmd->add_option("--screenshot", a->screenshots, "T:FILE.png: the rendered frame at simulated time T s (repeatable)");
    cmd->add_option("--fps", a->fps, "Video frames per simulated second")->check(CLI::Range(1.0, 240.0))->capture_default_str();
    cmd->add_option("--width", a->width, "Rendered frame width, pixels")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_option("--height", a->height, "Rendered frame height, pixels")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_option("--camera", a->camera, "chase, cockpit or orbit")->check(CLI::IsMember({"chase", "cockpit", "orbit"}));
    cmd->add_option("--peer-replay", a->peerReplay, "Another drive's telemetry CSV or motion recording (--record-motion) shown as the peer car (a ghost), its lap and gap in the HUD");
    cmd->add_option("--max-frames", a->maxFrames, "Window: quit after this many frames (automated runs)");
    cmd->callback([a] {
        const int rc = runReplay(*a);
        if (rc != 0) {
            std::fflush(stdout);
            std::exit(rc);
        }
    });
}

}  // namespace hd
