#include "app/DriveCommand.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "app/DriveSession.h"
#include "app/GameLoop.h"
#include "app/GestureSetup.h"
#include "app/NetworkDrive.h"
#include "input/InputConfig.h"

#ifndef HANDDRIVE_DATA_DIR
#define HANDDRIVE_DATA_DIR "."
#endif

namespace hd {

namespace {

// Rendering options (the renderer's part of `drive`): screenshots, video, window.
struct RenderArgs {
    std::vector<std::string> screenshots;  // "T:FILE.png"
    std::string record;
    double fps = 30.0;
    int width = 1280;
    int height = 720;
    std::string camera = "chase";
    bool debugDraw = false;
    std::string peerReplay;  // telemetry CSV of another drive, shown as the peer car
};

/// Runs a drive whose controls come from the hands in `a.input`.
int runGestureDrive(const DriveOptions& options, bool headless, const GameOptions& g, const GestureArgs& a) {
    InputConfig config;
    if (!a.controls.empty()) {
        auto c = loadInputConfig(a.controls);
        if (!c) {
            std::fprintf(stderr, "drive: %s\n", c.error().c_str());
            return 2;
        }
        config = *c;
    }
    auto setup = prepareGestures(a, config);
    if (!setup) {
        std::fprintf(stderr, "drive: %s\n", setup.error().c_str());
        return 2;
    }
    DriveOptions o = options;
    // A demo drive is one lap unless told otherwise; a video drives until it ends.
    if (setup->spec.kind == InputSpec::Kind::Demo && !o.durationS && !o.laps) o.laps = 1;
    if (setup->spec.live() && !o.durationS && !o.laps) o.durationS = 600.0;
    if (setup->spec.live() && (!g.screenshots.empty() || g.video)) {
        std::fputs("drive: recording a live camera drive is not supported; record the camera with `handdrive track --overlay`, "
                   "or drive from a video file\n", stderr);
        return 2;
    }
    auto session = DriveSession::create(o);
    if (!session) {
        std::fprintf(stderr, "%s\n", session.error().c_str());
        return 1;
    }
    return runHandsDrive("drive", **session, *setup, a, g, !headless);
}

int runDrive(const DriveOptions& options, bool headless, const RenderArgs& r, const GestureArgs& hands) {
    GameOptions g;
    g.dataDir = options.dataDir;
    g.trackName = options.track;
    g.width = r.width;
    g.height = r.height;
    g.videoFps = r.fps;
    g.camera = r.camera == "cockpit" ? CameraMode::Cockpit : r.camera == "orbit" ? CameraMode::Orbit : CameraMode::Chase;
    g.debugDraw = r.debugDraw;
    for (const auto& spec : r.screenshots) {
        auto shot = parseScreenshotSpec(spec);
        if (!shot) {
            std::fprintf(stderr, "drive: %s\n", shot.error().c_str());
            return 2;
        }
        g.screenshots.push_back(*shot);
    }
    if (!r.record.empty()) g.video = r.record;
    if (!r.peerReplay.empty()) {
        auto peer = loadPeerReplay(r.peerReplay, options.dataDir);
        if (!peer) {
            std::fprintf(stderr, "drive: --peer-replay: %s\n", peer.error().c_str());
            return 2;
        }
        g.peerReplay = std::move(*peer);
    }
    if (!hands.peer.empty() && headless && g.screenshots.empty() && !g.video) {
        // A drive with nothing to show runs as fast as it can: the two worlds would not share a clock.
        std::fputs("drive: --peer needs a window, or --screenshot/--record with --headless (the peer is shown, not simulated)\n", stderr);
        return 2;
    }
    if (!openPeer("drive", hands, g)) return 2;
    if (!headless && !std::getenv("DISPLAY")) {
        std::fputs("drive: no display (DISPLAY is unset); expected --headless\n", stderr);
        return 2;
    }
    if (!hands.input.empty()) {
        if (options.script || options.autopilot) {
            std::fputs("drive: expected one of --input, --script FILE or --autopilot, not several\n", stderr);
            return 2;
        }
        return runGestureDrive(options, headless, g, hands);
    }
    if (!hands.recordMotion.empty()) {
        // Scripts and the autopilot are deterministic already: the script or the autopilot is the recording.
        std::fputs("drive: --record-motion records drives with the hands (--input SOURCE); a --script or --autopilot drive replays as it is\n", stderr);
        return 2;
    }
    if (options.script.has_value() == options.autopilot) {
        std::fputs("drive: expected exactly one of --input SOURCE, --script FILE or --autopilot\n", stderr);
        return 2;
    }
    auto session = DriveSession::create(options);
    if (!session) {
        std::fprintf(stderr, "%s\n", session.error().c_str());
        return 1;
    }
    DriveSession& s = **session;
    auto sender = openOscSender(hands.osc);
    if (!sender) {
        std::fprintf(stderr, "drive: %s\n", sender.error().c_str());
        return 2;
    }
    if (*sender) std::fprintf(stderr, "drive: OSC: sending the controls and the car to %s, 30 bundles per simulated second\n", (*sender)->destination().c_str());
    // --osc without tracking: a bundle every 1/30 simulated second (every part Lost).
    std::int64_t bundles = 0;
    const auto send = [&](const Simulation& sim, const Controls& c) {
        if (!*sender || sim.time() + 0.5 * sim.dt() < static_cast<double>(bundles) / 30.0) return;
        (*sender)->sendFrame(oscFrameOf(bundles++, c, sim));
    };
    const auto planner = [&s](const Simulation&) { return s.plannedControls(); };
    const auto tick = [&s, &send](const Controls& c) {
        s.step(c);
        send(s.simulation(), s.simulation().appliedControls());
    };
    const auto finished = [&s] { return s.finished(); };
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (!headless) {
        rc = runWindowedGame(g, s.simulation(), planner, tick, finished);
    } else if (!g.screenshots.empty() || g.video) {
        rc = runRenderedDrive(g, s.simulation(), planner, tick, finished);
    } else {
        const double wall = runHeadless(s, [&](const Simulation& sim) { send(sim, sim.appliedControls()); });
        std::fputs(driveSummary(s, wall).c_str(), stdout);
        if (g.peerReplay) std::printf("drive: %s\n", peerSummaryLine(g.peerReplay, s.simulation()).c_str());
        return 0;
    }
    std::fputs(driveSummary(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()).c_str(), stdout);
    return rc;
}

}  // namespace

void addDriveCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("drive", "Drive the car: with the hands (--input), from a JSON script, or with the autopilot; headless as fast as possible");
    auto options = std::make_shared<DriveOptions>();
    auto headless = std::make_shared<bool>(false);
    options->dataDir = HANDDRIVE_DATA_DIR;
    auto scriptStr = std::make_shared<std::string>();
    auto telemetryStr = std::make_shared<std::string>();
    auto dataDirStr = std::make_shared<std::string>(options->dataDir.string());
    auto duration = std::make_shared<double>(0.0);
    auto laps = std::make_shared<int>(0);

    cmd->add_flag("--headless", *headless, "Run without a window (as fast as possible; rendered offscreen if --screenshot/--record)");
    auto* scriptOpt = cmd->add_option("--script", *scriptStr, "JSON drive script (see game/sim/DRIVE_SCRIPT.md)");
    auto* autoOpt = cmd->add_flag("--autopilot", options->autopilot, "Let the built-in autopilot drive");
    scriptOpt->excludes(autoOpt);
    cmd->add_option("--track", options->track, "Track name: assets/tracks/<NAME>.json, or 'flat' for endless flat asphalt")->capture_default_str();
    auto carStr = std::make_shared<std::string>();
    cmd->add_option("--car", *carStr, "Car settings JSON (e.g. assets/cars/compact.json); default: built-in compact");
    auto* durationOpt = cmd->add_option("--duration", *duration, "Simulated seconds (default: script end + 5 s; autopilot: 3 laps)");
    auto* lapsOpt = cmd->add_option("--laps", *laps, "Stop after this many completed laps")->check(CLI::PositiveNumber);
    cmd->add_option("--telemetry", *telemetryStr, "Write telemetry CSV here");
    cmd->add_option("--telemetry-interval", options->telemetryIntervalS, "Seconds between telemetry rows (0 = every tick)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--hz", options->tickRateHz, "Physics ticks per second")->check(CLI::Range(60.0, 1000.0))->capture_default_str();
    cmd->add_option("--data-dir", *dataDirStr, "Folder that holds assets/")->capture_default_str();
    auto render = std::make_shared<RenderArgs>();
    cmd->add_option("--screenshot", render->screenshots, "T:FILE.png: the rendered frame at simulated time T s (repeatable)");
    cmd->add_option("--record", render->record, "Write a video (.mp4 or .avi) of the drive, frame rate in simulated time");
    cmd->add_option("--fps", render->fps, "Video frames per simulated second")->check(CLI::Range(1.0, 240.0))->capture_default_str();
    cmd->add_option("--width", render->width, "Rendered frame width, pixels")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_option("--height", render->height, "Rendered frame height, pixels")->check(CLI::Range(64, 8192))->capture_default_str();
    cmd->add_option("--camera", render->camera, "chase, cockpit or orbit")->check(CLI::IsMember({"chase", "cockpit", "orbit"}));
    cmd->add_flag("--debug-draw", render->debugDraw, "Overlay the simulation's debug lines on rendered frames");
    cmd->add_option("--peer-replay", render->peerReplay,
                    "Another drive's telemetry CSV or motion recording (--record-motion) shown as the peer car (blue), its lap and gap in the HUD: a ghost, or the peer without a network");
    auto hands = std::make_shared<GestureArgs>();
    addGestureOptions(cmd, *hands);
    cmd->add_option("--controls", hands->controls, "Controls file (hand buttons, gesture settings); default: built in");

    cmd->callback([=] {
        DriveOptions o = *options;
        if (!scriptStr->empty()) o.script = *scriptStr;
        if (!telemetryStr->empty()) o.telemetry = *telemetryStr;
        if (!carStr->empty()) o.car = *carStr;
        o.dataDir = *dataDirStr;
        if (durationOpt->count() > 0) o.durationS = *duration;
        if (lapsOpt->count() > 0) o.laps = *laps;
        const int rc = runDrive(o, *headless, *render, *hands);
        if (rc != 0) {
            std::fflush(stdout);
            std::exit(rc);  // the error line is already printed; CLI11 would add a --help hint
        }
    });
}

}  // namespace hd
