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
#include "app/GestureDrive.h"
#include "gesture/GestureProfile.h"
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
};

// Gesture options: who drives when the hands do.
struct GestureArgs {
    std::string input;     // "demo", "camera", "camera:N" or a video file; empty = script/autopilot
    std::string size;      // resize camera/file frames
    bool mirrored = false;
    double delayS = kDefaultPipelineDelayS;
    std::string controls;  // controls file (hand buttons, gesture settings)
    std::string profile;   // gesture profile; empty = the calibrated one if any (not for the demo)
};

/// Runs a drive whose controls come from the hands in `args.input`.
int runGestureDrive(const DriveOptions& options, bool headless, const GameOptions& g, const GestureArgs& a) {
    auto spec = InputSpec::parse(a.input);
    if (!spec) {
        std::fprintf(stderr, "drive: %s\n", spec.error().c_str());
        return 2;
    }
    if (spec->live()) {
        // Name the camera as given (camera:7), so the line says which input was refused.
        std::fprintf(stderr, "drive: --input %s is a live camera and runs in real time: use `handdrive play --input %s` (headless live drives are not built yet)\n",
                     a.input.c_str(), a.input.c_str());
        return 2;
    }
    InputConfig config;
    if (!a.controls.empty()) {
        auto c = loadInputConfig(a.controls);
        if (!c) {
            std::fprintf(stderr, "drive: %s\n", c.error().c_str());
            return 2;
        }
        config = *c;
    }
    DriveOptions o = options;
    // A demo drive is one lap unless told otherwise; a video drives until it ends.
    if (spec->kind == InputSpec::Kind::Demo && !o.durationS && !o.laps) o.laps = 1;
    auto session = DriveSession::create(o);
    if (!session) {
        std::fprintf(stderr, "%s\n", session.error().c_str());
        return 1;
    }
    DriveSession& s = **session;
    GestureSourceSettings gs;
    gs.mirrored = a.mirrored;
    if (!a.size.empty()) {
        auto size = parseFrameSize(a.size);
        if (!size) {
            std::fprintf(stderr, "drive: --size: %s\n", size.error().c_str());
            return 2;
        }
        gs.size = *size;
    }
    GestureDriveSettings ds;
    ds.pipelineDelayS = a.delayS;
    ds.gestures = gestureSettingsFrom(config, spec->kind == InputSpec::Kind::Demo ? false : a.mirrored);
    // The demo person performs the defaults; the player's own calibration is for the player.
    gs.demo.gestures = ds.gestures;
    if (!a.profile.empty() || spec->kind != InputSpec::Kind::Demo) {
        const ProfileLoad p = loadProfileOrDefaults(a.profile.empty() ? defaultProfilePath() : std::filesystem::path(a.profile));
        if (!p.message.empty()) std::fprintf(stderr, "drive: %s\n", p.message.c_str());
        else if (!a.profile.empty() && !p.profile) {
            std::fprintf(stderr, "drive: --profile %s: no such file (expected a profile from `handdrive calibrate`)\n", a.profile.c_str());
            return 2;
        }
        if (p.profile) ds.gestures = p.profile->applyTo(ds.gestures);
    }
    gs.demo.durationS = std::min(s.durationS(), 3600.0);
    auto source = GestureSource::open(*spec, s.simulation(), gs);
    if (!source) {
        std::fprintf(stderr, "drive: %s\n", source.error().c_str());
        return 2;
    }
    GestureDrive hands(std::move(*source), ds);
    bool ended = false;
    const auto planner = [&](const Simulation& sim) {
        auto c = hands.controlsFor(sim);
        if (!c) {
            ended = true;
            Controls stop;
            stop.zone = PedalZone::Brake;
            return stop;
        }
        for (const HandButtonEvent& e : hands.events())
            if (e.action == GameAction::Reset) s.simulation().resetToTrack();
        return *c;
    };
    const auto tick = [&s, &ended](const Controls& c) {
        if (!ended) s.step(c);
    };
    const auto finished = [&s, &ended] { return ended || s.finished(); };
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (!headless) {
        rc = runWindowedGame(g, s.simulation(), planner, tick, finished);
    } else if (!g.screenshots.empty() || g.video) {
        rc = runRenderedDrive(g, s.simulation(), planner, tick, finished);
    } else {
        while (!finished()) tick(planner(s.simulation()));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ended) std::printf("drive: %s; the drive ends here\n", hands.endMessage().c_str());
    std::printf("drive: %lld frames from %s tracked\n", static_cast<long long>(hands.framesTaken()), a.input.c_str());
    std::fputs(driveSummary(s, wall).c_str(), stdout);
    return rc;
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
    const auto planner = [&s](const Simulation&) { return s.plannedControls(); };
    const auto tick = [&s](const Controls& c) { s.step(c); };
    const auto finished = [&s] { return s.finished(); };
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (!headless) {
        rc = runWindowedGame(g, s.simulation(), planner, tick, finished);
    } else if (!g.screenshots.empty() || g.video) {
        rc = runRenderedDrive(g, s.simulation(), planner, tick, finished);
    } else {
        const double wall = runHeadless(s);
        std::fputs(driveSummary(s, wall).c_str(), stdout);
        return 0;
    }
    std::fputs(driveSummary(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()).c_str(), stdout);
    return rc;
}

}  // namespace

void addDriveCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("drive", "Drive the car: from a JSON script or with the autopilot");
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
    auto hands = std::make_shared<GestureArgs>();
    cmd->add_option("--input", hands->input, "Drive with the hands: demo (a synthetic driver), a video FILE (camera:N: use play)");
    cmd->add_option("--size", hands->size, "Resize --input frames to WxH first, e.g. 640x480");
    cmd->add_flag("--mirrored", hands->mirrored, "The --input image is mirrored (selfie view)");
    cmd->add_option("--pipeline-delay", hands->delayS, "Seconds from a frame's timestamp to its controls applied")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--profile", hands->profile, "Gesture profile from `handdrive calibrate` (default: yours, if calibrated; the demo uses the defaults)");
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
