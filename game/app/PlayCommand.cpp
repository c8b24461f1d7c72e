#include "app/PlayCommand.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/DriveSession.h"
#include "app/GameLoop.h"
#include "app/GestureSetup.h"

namespace hd {

namespace {

struct PlayArgs {
    GameOptions game;
    std::string dataDir = HANDDRIVE_DATA_DIR;
    std::vector<std::string> screenshots;
    std::string record;
    std::string camera = "chase";
    bool headless = false;
    bool autopilot = false;
    bool noVsync = false;
    bool noHud = false;
    std::string controls;
    std::string peerReplay;
    GestureArgs hands;
};

int runPlay(PlayArgs& a) {
    GameOptions& o = a.game;
    o.dataDir = a.dataDir;
    o.vsync = !a.noVsync;
    o.hud = !a.noHud;
    if (a.camera == "cockpit") o.camera = CameraMode::Cockpit;
    else if (a.camera == "orbit") o.camera = CameraMode::Orbit;
    else o.camera = CameraMode::Chase;
    for (const auto& s : a.screenshots) {
        auto spec = parseScreenshotSpec(s);
        if (!spec) {
            std::fprintf(stderr, "play: %s\n", spec.error().c_str());
            return 2;
        }
        o.screenshots.push_back(*spec);
    }
    if (!a.record.empty()) o.video = a.record;
    if (!a.peerReplay.empty()) {
        auto peer = loadPeerReplay(a.peerReplay, o.dataDir);
        if (!peer) {
            std::fprintf(stderr, "play: --peer-replay: %s\n", peer.error().c_str());
            return 2;
        }
        o.peerReplay = std::move(*peer);
    }
    if (!openPeer("play", a.hands, o)) return 2;
    {
        // Keys and sensitivity: --controls FILE, else the defaults shipped in assets/config/controls.json.
        const std::filesystem::path file = a.controls.empty() ? o.dataDir / "assets/config/controls.json" : std::filesystem::path(a.controls);
        std::error_code ec;
        if (!a.controls.empty() || std::filesystem::exists(file, ec)) {
            auto cfg = loadInputConfig(file);
            if (!cfg) {
                std::fprintf(stderr, "play: %s\n", cfg.error().c_str());
                return 2;
            }
            o.input = *cfg;
        }
    }
    const bool headless = a.headless || !o.screenshots.empty() || o.video || !std::getenv("DISPLAY");
    if (!a.hands.input.empty()) {
        auto setup = prepareGestures(a.hands, o.input);
        if (!setup) {
            std::fprintf(stderr, "play: %s\n", setup.error().c_str());
            return 2;
        }
        DriveOptions d;
        d.dataDir = o.dataDir;
        d.track = o.trackName;
        if (o.durationS > 0.0) d.durationS = o.durationS;
        else if (headless) d.durationS = 20.0;
        auto session = DriveSession::create(d);
        if (!session) {
            std::fprintf(stderr, "play: %s\n", session.error().c_str());
            return 1;
        }
        return runHandsDrive("play", **session, *setup, a.hands, o, !headless);
    }
    if (!a.hands.recordMotion.empty()) {
        std::fputs("play: --record-motion records the gesture game (--input SOURCE); the keyboard game is not recorded yet\n", stderr);
        return 2;
    }
    auto track = Track::load(trackPath(o.dataDir, o.trackName));
    if (!track) {
        std::fprintf(stderr, "play: %s\n", track.error().c_str());
        return 1;
    }
    auto shared = std::make_shared<const Track>(std::move(*track));
    Simulation sim(shared);
    if (headless) {
        if (o.durationS <= 0.0) {
            double last = 0.0;
            for (const auto& s : o.screenshots) last = std::max(last, s.first);
            o.durationS = o.video ? std::max(last, 20.0) : last;
        }
        return runRenderedDrive(o, sim, autopilotPlanner(sim));
    }
    return runWindowedGame(o, sim, a.autopilot ? autopilotPlanner(sim) : ControlPlanner{});
}

}  // namespace

void addPlayCommand(CLI::App& app) {
    auto a = std::make_shared<PlayArgs>();
    CLI::App* cmd = app.add_subcommand("play", "The game in a window: your hands (--input camera|FILE|demo), the keyboard or a gamepad (headless: a drive to screenshots/video)");
    cmd->add_option("--track", a->game.trackName, "track name (assets/tracks/<name>.json)");
    cmd->add_flag("--headless", a->headless, "no window: render offscreen through EGL (default without DISPLAY)");
    cmd->add_flag("--autopilot", a->autopilot, "let the built-in driver drive in the window");
    cmd->add_option("--screenshot", a->screenshots, "T:FILE.png, the frame at simulated time T s (repeatable)");
    cmd->add_option("--record", a->record, "write a video (.mp4 or .avi) of the drive");
    cmd->add_option("--fps", a->game.videoFps, "video frames per simulated second")->check(CLI::Range(1.0, 240.0));
    cmd->add_option("--duration", a->game.durationS, "headless: simulated seconds to drive");
    cmd->add_option("--width", a->game.width, "pixels")->check(CLI::Range(64, 8192));
    cmd->add_option("--height", a->game.height, "pixels")->check(CLI::Range(64, 8192));
    cmd->add_option("--camera", a->camera, "chase, cockpit or orbit")->check(CLI::IsMember({"chase", "cockpit", "orbit"}));
    cmd->add_option("--msaa", a->game.msaaSamples, "multisample anti-aliasing samples (0 = off, -1 = auto: 4 on GPUs, off on llvmpipe)")->check(CLI::Range(-1, 16));
    cmd->add_option("--render-scale", a->game.renderScale, "3D resolution share 0.25..1 (default: 0.6 in a window on llvmpipe, else 1)")
        ->check(CLI::Range(0.25, 1.0));
    cmd->add_flag("--no-vsync", a->noVsync, "do not wait for the display refresh");
    cmd->add_flag("--fullscreen", a->game.fullscreen, "start fullscreen (F11 toggles)");
    cmd->add_flag("--no-hud", a->noHud, "hide the HUD");
    cmd->add_flag("--debug-draw", a->game.debugDraw, "overlay the simulation's debug lines (wheel rays, velocity; F3 toggles)");
    cmd->add_option("--controls", a->controls, "JSON file with key bindings and steering sensitivity (default assets/config/controls.json)");
    addGestureOptions(cmd, a->hands);
    cmd->add_option("--peer-replay", a->peerReplay,
                    "Another drive's telemetry CSV or motion recording (--record-motion) shown as the peer car (a ghost), its lap and gap in the HUD");
    cmd->add_option("--max-frames", a->game.maxFrames, "window: quit after this many frames (automated runs)");
    cmd->add_option("--data-dir", a->dataDir, "folder holding shaders/ and assets/");
    cmd->callback([a] {
        const int rc = runPlay(*a);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

namespace {

/// True when a webcam is plugged in and opens, as `--input camera` would find it (Linux: a
/// /dev/video* node first, so a machine without one is not probed at all).
bool webcamAvailable() {
    std::error_code ec;
    bool node = false;
    for (const auto& e : std::filesystem::directory_iterator("/dev", ec))
        if (e.path().filename().string().rfind("video", 0) == 0) node = true;
    // Opened here and again by the game: the price of deciding before the window opens.
    return node && openFirstCamera().has_value();
}

}  // namespace

int runDefaultGame(const std::filesystem::path& dataDir) {
    if (std::getenv("DISPLAY")) {
        PlayArgs a;
        a.dataDir = dataDir.string();
        if (webcamAvailable()) {
            std::printf("handdrive: webcam found: drive with your hands (right hand: the wheel; left hand's height: "
                        "forward / neutral / brake / reverse). F2 calibrates, the keyboard takes over while used.\n");
            a.hands.input = "camera";
        } else {
            std::printf("handdrive: no webcam found, so the demo driver drives with their hands (tracked live, top right). "
                        "To drive yourself: plug in a webcam and run tools/run.sh again, or use the keyboard now "
                        "(arrows or WASD take over while pressed).\n");
            a.hands.input = "demo";
        }
        std::fflush(stdout);
        return runPlay(a);
    }
    // No display: a headless demo drive, the synthetic driver's hands driving, rendered offscreen
    // with the tracking views, and the telemetry beside it. 30 simulated seconds at 960x540 keep
    // it to about a minute on llvmpipe.
    std::error_code ec;
    std::filesystem::create_directories("out", ec);
    std::printf("handdrive: no display; a 30 s demo drive (a synthetic driver's hands, tracked) -> out/drive.mp4, "
                "telemetry out/drive_telemetry.csv\n");
    std::fflush(stdout);
    DriveOptions d;
    d.dataDir = dataDir;
    d.durationS = 30.0;
    d.telemetry = "out/drive_telemetry.csv";
    auto session = DriveSession::create(d);
    if (!session) {
        std::fprintf(stderr, "handdrive: %s\n", session.error().c_str());
        return 1;
    }
    GestureArgs hands;
    hands.input = "demo";
    auto setup = prepareGestures(hands, InputConfig{});
    if (!setup) {
        std::fprintf(stderr, "handdrive: %s\n", setup.error().c_str());
        return 1;
    }
    GameOptions o;
    o.dataDir = dataDir;
    o.width = 960;
    o.height = 540;
    o.video = "out/drive.mp4";
    const int rc = runHandsDrive("handdrive", **session, *setup, hands, o, false);
    if (rc == 0) std::printf("handdrive: wrote out/drive.mp4 and out/drive_telemetry.csv\n");
    return rc;
}

}  // namespace hd
