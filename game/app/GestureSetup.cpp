#include "app/GestureSetup.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "app/DriveSession.h"
#include "app/NetworkDrive.h"
#include "app/PeerLink.h"
#include "app/TrackingViews.h"
#include "gesture/GestureProfile.h"

namespace hd {

void addGestureOptions(CLI::App* cmd, GestureArgs& a) {
    cmd->add_option("--input", a.input, "Drive with your hands: camera, camera:N, a video FILE, or demo (a synthetic driver); "
                                        "osc:PORT: from the network (another HandDrive, or /handdrive/controls from any OSC tool)");
    cmd->add_option("--size", a.size, "Resize --input frames to WxH first, e.g. 640x480");
    cmd->add_flag("--mirrored", a.mirrored, "The --input image is mirrored (selfie view)");
    cmd->add_option("--pipeline-delay", a.delayS, "Files and the demo: seconds from a frame's timestamp to its controls applied")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--profile", a.profile, "Gesture profile from `handdrive calibrate` (default: yours if calibrated; not for the demo)");
    cmd->add_flag("--no-pip", a.noPictureInPicture, "Hide the camera picture-in-picture (F4 toggles)");
    cmd->add_flag("--no-avatar", a.noVirtualPerson, "Hide the virtual person (F5 toggles)");
    cmd->add_flag("--latency", a.latency, "Show each pipeline stage's latency (F6 toggles)");
    cmd->add_option("--osc", a.osc, "Send each frame's OSC bundle (motion, controls, car; README 'OSC address space v1') to HOST:PORT");
    cmd->add_option("--osc-bind", a.oscBind, "--input osc:PORT and --peer listen on this address (default: loopback only)");
    cmd->add_option("--peer", a.peer, "Share the world with another HandDrive at HOST:PORT: send this car there, show theirs (blue) with its lap and gap");
    cmd->add_option("--peer-port", a.peerPort, "--peer: the port the other's car arrives on (default: the same number as the peer's port)")
        ->check(CLI::Range(1, 65535));
    cmd->add_option("--record-motion", a.recordMotion,
                    "Record the motion frames and the controls applied, by tick, to FILE for `handdrive replay FILE`");
}

bool openPeer(const char* command, const GestureArgs& a, GameOptions& game) {
    if (a.peer.empty()) return true;
    auto link = PeerLink::open(a.peer, a.peerPort, a.oscBind);
    if (!link) {
        std::fprintf(stderr, "%s: %s\n", command, link.error().c_str());
        return false;
    }
    game.peerLink = std::move(*link);
    std::fprintf(stderr, "%s: %s\n", command, game.peerLink->describe().c_str());
    return true;
}

std::expected<GestureSetup, std::string> prepareGestures(const GestureArgs& a, const InputConfig& config) {
    GestureSetup g;
    auto spec = InputSpec::parse(a.input);
    if (!spec) return std::unexpected(spec.error());
    g.spec = *spec;
    const bool demo = g.spec.kind == InputSpec::Kind::Demo;
    // The generator's camera is never mirrored; everything downstream follows this one flag.
    const bool mirrored = !demo && a.mirrored;
    g.source.mirrored = mirrored;
    if (!a.size.empty()) {
        auto size = parseFrameSize(a.size);
        if (!size) return std::unexpected("--size: " + size.error());
        g.source.size = *size;
    }
    g.gestures = gestureSettingsFrom(config, mirrored);
    // The demo person performs the defaults; the player's own calibration is for the player.
    g.source.demo.gestures = g.gestures;
    if (!a.profile.empty() || !demo) {
        g.toggles.profilePath = a.profile.empty() ? defaultProfilePath() : std::filesystem::path(a.profile);
        const ProfileLoad p = loadProfileOrDefaults(g.toggles.profilePath);
        g.notice = p.message;
        g.toggles.offerCalibration = !p.profile;
        if (!a.profile.empty() && !p.profile && p.message.empty())
            return std::unexpected("--profile " + a.profile + ": no such file (expected a profile from `handdrive calibrate`)");
        if (p.profile) g.gestures = p.profile->applyTo(g.gestures);
    }
    g.toggles.gestures = g.gestures;
    g.toggles.mirrored = mirrored;
    g.toggles.pictureInPicture = !a.noPictureInPicture;
    g.toggles.virtualPerson = !a.noVirtualPerson;
    g.toggles.latency = a.latency;
    return g;
}

namespace {

/// A live (real-time) drive: the pipeline's threads, in a window or headless.
int runLive(const char* command, DriveSession& s, const GestureSetup& setup, std::unique_ptr<GestureSource> source,
            const GameOptions& game, bool window, OscSender* sender) {
    LivePipelineSettings ls;
    ls.gestures = setup.gestures;
    if (sender)
        ls.onTracked = [sender](const GestureSample& g, const std::vector<ShapeEvent>& events, const std::optional<SimSnapshot>& snap) {
            std::vector<OscShapeEvent> shapes;
            for (const ShapeEvent& e : events) shapes.push_back({e.hand, e.kind == ShapeEvent::Kind::Press, 0});
            sender->sendFrame(oscFrameOf(g.motion, g.image.size(), g.controls, snap ? snap->current : CarState{}, snap ? snap->lap : 0), shapes);
        };
    ls.reset = [&s] { s.resetToTrack(); };
    if (MotionRecorder* rec = s.recorder())
        ls.onMotionApplied = [&s, rec](const MotionFrame& m) { rec->motion(s.simulation().tick(), m); };
    // Capture -> applied of every frame, for the summary (the simulation thread appends).
    std::mutex latencyMutex;
    std::vector<double> captureToAppliedMs;
    ls.onApplied = [&](const LatencySample& l) {
        if (!l.fromFrame) return;
        std::lock_guard lock(latencyMutex);
        if (captureToAppliedMs.size() < 1'000'000) captureToAppliedMs.push_back(std::chrono::duration<double, std::milli>(l.appliedAt - l.capturedAt).count());
    };
    LivePipeline pipeline(std::move(source), s.simulation(), ls, [&s](const Controls& c) { s.step(c); }, [&s] { return s.finished(); });
    if (sender) std::fprintf(stderr, "%s: OSC: sending each frame to %s\n", command, sender->destination().c_str());
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (window) {
        rc = runLiveGame(game, s.simulation(), pipeline, setup.toggles);
    } else {
        // Headless and live: the drive runs in real time until it finishes; the main thread only
        // reports what happens.
        pipeline.start();
        std::string said;
        while (!pipeline.finished()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            if (const std::string m = pipeline.inputMessage(); !m.empty() && said.empty()) {
                said = m;
                std::fprintf(stderr, "%s: %s: the failsafe brakes the car; the drive goes on to its end\n", command, m.c_str());
            }
        }
        pipeline.stop();
        const LiveLatency l = pipeline.latency();
        std::sort(captureToAppliedMs.begin(), captureToAppliedMs.end());
        auto at = [&](double q) {
            return captureToAppliedMs.empty() ? 0.0 : captureToAppliedMs[static_cast<std::size_t>(q * static_cast<double>(captureToAppliedMs.size() - 1))];
        };
        std::printf("%s: %lld frames taken, %lld tracked; capture -> applied median %.2f ms, 95th percentile %.2f ms\n", command,
                    static_cast<long long>(l.framesCaptured), static_cast<long long>(l.framesTracked), at(0.5), at(0.95));
    }
    std::fputs(driveSummary(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()).c_str(), stdout);
    return rc;
}

}  // namespace

int runHandsDrive(const char* command, DriveSession& s, const GestureSetup& setup, const GestureArgs& a, const GameOptions& game,
                  bool window) {
    if (!setup.notice.empty()) std::fprintf(stderr, "%s: %s\n", command, setup.notice.c_str());
    if (setup.spec.kind == InputSpec::Kind::Osc) return runNetworkDrive(command, s, setup, a, game, window);
    auto sender = openOscSender(a.osc);
    if (!sender) {
        std::fprintf(stderr, "%s: %s\n", command, sender.error().c_str());
        return 2;
    }
    GestureSourceSettings gs = setup.source;
    gs.demo.durationS = std::min(s.durationS(), 3600.0);
    auto source = GestureSource::open(setup.spec, s.simulation(), gs);
    if (!source) {
        std::fprintf(stderr, "%s: %s\n", command, source.error().c_str());
        return 2;
    }
    // Cameras run in real time; so does anything shown in a window (a video at its own frame rate).
    const bool live = setup.spec.live() || window;
    std::unique_ptr<MotionRecorder> recorder;
    if (!a.recordMotion.empty()) {
        MotionRecordingHeader h;
        h.track = s.options().track;
        h.car = s.options().car ? s.options().car->string() : std::string();
        h.tickRateHz = s.options().tickRateHz;
        if (!live) h.pipelineDelayS = a.delayS;
        h.input = a.input;
        h.mode = live ? "live" : "deterministic";
        h.command = command;
        auto r = MotionRecorder::open(a.recordMotion, h);
        if (!r) {
            std::fprintf(stderr, "%s: --record-motion: %s\n", command, r.error().c_str());
            return 2;
        }
        recorder = std::move(*r);
        s.setRecorder(recorder.get());
    }
    // The end record, once the thread that stepped the simulation has stopped.
    const auto finishRecording = [&](int rc) {
        if (!recorder) return rc;
        s.setRecorder(nullptr);
        if (auto done = recorder->finish(s.simulation().tick()); !done) {
            std::fprintf(stderr, "%s: %s\n", command, done.error().c_str());
            return rc == 0 ? 1 : rc;
        }
        std::printf("%s: recorded %llu motion frames and %llu controls records over %llu ticks to %s\n", command,
                    static_cast<unsigned long long>(recorder->motionRecords()),
                    static_cast<unsigned long long>(recorder->controlsRecords()),
                    static_cast<unsigned long long>(s.simulation().tick()), recorder->path().string().c_str());
        return rc;
    };
    if (live) return finishRecording(runLive(command, s, setup, std::move(*source), game, window, sender->get()));

    if (*sender) std::fprintf(stderr, "%s: OSC: sending each frame to %s\n", command, (*sender)->destination().c_str());
    GestureDriveSettings ds;
    ds.pipelineDelayS = a.delayS;
    ds.gestures = setup.gestures;
    if (MotionRecorder* rec = recorder.get()) ds.onFrame = [&s, rec](const MotionFrame& m) { rec->motion(s.simulation().tick(), m); };
    GestureDrive hands(std::move(*source), ds);
    TrackingViews views;
    const TrackingToggles& toggles = setup.toggles;
    bool ended = false;
    std::int64_t sentFrames = 0;
    const auto planner = [&](const Simulation& sim) {
        auto c = hands.controlsFor(sim);
        // --osc: the bundle of each frame as it is taken, with the controls it gave.
        if (*sender && c && hands.framesTaken() != sentFrames && hands.lastFrame()) {
            sentFrames = hands.framesTaken();
            std::vector<OscShapeEvent> shapes;
            for (const ShapeEvent& e : hands.source().tracker().shapeEvents()) shapes.push_back({e.hand, e.kind == ShapeEvent::Kind::Press, 0});
            (*sender)->sendFrame(oscFrameOf(hands.lastFrame()->motion, hands.lastFrame()->image.size(), hands.gestures().controls(), sim), shapes);
        }
        if (!c) {
            ended = true;
            Controls stop;
            stop.zone = PedalZone::Brake;
            return stop;
        }
        for (const HandButtonEvent& e : hands.events())
            if (e.action == GameAction::Reset) s.resetToTrack();
        return *c;
    };
    const auto tick = [&s, &ended](const Controls& c) {
        if (!ended) s.step(c);
    };
    const auto finished = [&s, &ended] { return ended || s.finished(); };
    FrameExtras extras;
    extras.overlays = [&]() -> const SceneOverlays* {
        const TrackedFrame* f = hands.lastFrame();
        if (!f) return nullptr;
        views.update(f->image, f->motion, hands.gestures().view(), toggles.mirrored);
        return views.overlays(toggles.pictureInPicture, toggles.virtualPerson);
    };
    extras.message = [&] { return hands.gestures().status(); };
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (!game.screenshots.empty() || game.video) {
        rc = runRenderedDrive(game, s.simulation(), planner, tick, finished, extras);
    } else {
        while (!finished()) tick(planner(s.simulation()));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ended) std::printf("%s: %s; the drive ends here\n", command, hands.endMessage().c_str());
    std::printf("%s: %lld frames from %s tracked\n", command, static_cast<long long>(hands.framesTaken()), a.input.c_str());
    std::fputs(driveSummary(s, wall).c_str(), stdout);
    if (game.peerReplay) std::printf("%s: %s\n", command, peerSummaryLine(game.peerReplay, s.simulation()).c_str());
    return finishRecording(rc);
}

}  // namespace hd
