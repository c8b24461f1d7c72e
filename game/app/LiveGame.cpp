#include "app/LiveGame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/TrackingViews.h"
#include "gesture/Calibration.h"
#include "input/KeyboardDriver.h"
#include "platform/GlfwWindow.h"
#include "render/CarPose.h"
#include "render/GameScene.h"

namespace hd {

namespace {

HudData hudOf(const SimSnapshot& s, const CarState& car, float fps, bool paused, CameraMode cam) {
    HudData h;
    h.speedKmh = car.speedMps * 3.6f;
    h.zone = displayedZone(s.applied);
    h.steer = car.steerInput;
    h.gear = car.gear;
    h.fps = fps;
    h.paused = paused;
    h.camera = cam;
    if (s.hasTrack) {
        h.lap = std::max(s.lap, 1);
        h.lapTimeS = s.lapTimeS;
        h.bestLapS = s.bestLapS;
        h.checkpoint = s.checkpoint;
        h.checkpointCount = s.checkpointCount;
    }
    return h;
}

}  // namespace

std::string latencyText(const LiveLatency& l, double fps) {
    const double frameMs = 1000.0 / std::max(1.0, fps);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "pipeline latency (ms, share of a %.0f fps frame)\n"
                  "  tracker                %6.2f  %.2f\n"
                  "  capture -> gestures    %6.2f  %.2f\n"
                  "  gestures -> applied    %6.2f  %.2f\n"
                  "  capture -> applied     %6.2f  %.2f\n"
                  "frames taken %lld, tracked %lld",
                  fps, l.trackMs, l.trackMs / frameMs, l.captureToTrackedMs, l.captureToTrackedMs / frameMs, l.trackedToAppliedMs,
                  l.trackedToAppliedMs / frameMs, l.captureToAppliedMs, l.captureToAppliedMs / frameMs,
                  static_cast<long long>(l.framesCaptured), static_cast<long long>(l.framesTracked));
    return buf;
}

int runLiveGame(const GameOptions& o, Simulation& sim, LivePipeline& pipeline, TrackingToggles toggles) {
    auto win = openGameWindow(o, sim);
    if (!win) {
        std::fprintf(stderr, "play: %s\n", win.error().c_str());
        return 1;
    }
    GlfwWindow& window = **win;
    std::optional<PeerGhost> peer;  // --peer-replay
    if (o.peerReplay) peer.emplace(o.peerReplay);
    auto scene = makeScene(o, sim, window.handle());  // before the simulation thread owns `sim`
    if (!scene) {
        std::fprintf(stderr, "play: %s\n", scene.error().c_str());
        return 1;
    }
    window.setKeyBindings(o.input.keys);
    KeyboardDriver keyboard(o.input.keyboard);
    TrackingViews views;
    bool paused = false;
    bool debugDraw = o.debugDraw;
    pipeline.setDebugDraw(debugDraw);
    double last = window.timeS();
    float fps = 60.0f;
    int frames = 0;
    std::string lostNotice;
    // Guided calibration (F2): prompts on the HUD, every tracked frame goes into the fit.
    std::optional<Calibration> calibration;
    std::optional<GestureSample> gesture;  // the newest the tracking thread published
    std::uint64_t gestureSeen = 0;
    std::string notice;
    double noticeUntil = 0.0;
    auto say = [&](const std::string& text, double seconds) {
        notice = text;
        noticeUntil = window.timeS() + seconds;
        std::printf("play: %s\n", text.c_str());
    };
    if (toggles.offerCalibration)
        say("first start: press F2 to calibrate your wheel and pedal zones (the defaults drive until then)", 12.0);
    pipeline.start();
    while (!window.shouldClose() && !pipeline.finished()) {
        auto togglePause = [&] {
            paused = !paused;
            pipeline.setPaused(paused);
        };
        for (GameKey k : window.pollEvents()) {
            switch (k) {
                case GameKey::Quit: window.requestClose(); break;
                case GameKey::Pause: togglePause(); break;
                case GameKey::Reset: pipeline.requestReset(), keyboard.reset(); break;
                case GameKey::Camera: (*scene)->cycleCamera(); break;
                case GameKey::Fullscreen: window.toggleFullscreen(); break;
                case GameKey::DebugDraw:
                    debugDraw = !debugDraw;
                    pipeline.setDebugDraw(debugDraw);
                    break;
                case GameKey::PictureInPicture: toggles.pictureInPicture = !toggles.pictureInPicture; break;
                case GameKey::VirtualPerson: toggles.virtualPerson = !toggles.virtualPerson; break;
                case GameKey::Latency: toggles.latency = !toggles.latency; break;
                case GameKey::Calibrate:  // starts the calibration, or starts it again
                    if (!toggles.profilePath.empty()) calibration.emplace(toggles.mirrored);
                    break;
            }
        }
        for (const HandButtonEvent& e : pipeline.takeEvents()) {
            switch (e.action) {
                case GameAction::Camera: (*scene)->cycleCamera(); break;
                case GameAction::Reset: pipeline.requestReset(); break;
                case GameAction::Pause: togglePause(); break;
                case GameAction::None: break;
            }
        }
        const double now = window.timeS();
        const double frameDt = std::clamp(now - last, 0.0, 0.25);
        last = now;
        if (frameDt > 0.0) fps = fps + (static_cast<float>(1.0 / frameDt) - fps) * 0.05f;

        const SimSnapshot snap = pipeline.snapshot().value_or(SimSnapshot{});
        std::optional<Controls> manual;
        if (!paused)
            if (const ManualInput m = manualControls(window, keyboard, o.input, static_cast<float>(frameDt), snap.current.speedMps); m.inUse)
                manual = m.controls;
        pipeline.setManualControls(manual);
        // Interpolate between the last two ticks by the wall time since the last one.
        const double since = std::chrono::duration<double>(LiveClock::now() - snap.tickedAt).count();
        const float alpha = paused ? 1.0f : static_cast<float>(std::clamp(since / snap.dtS, 0.0, 1.0));
        const CarState car = interpolate(snap.previous, snap.current, alpha);
        (*scene)->updateCamera(paused ? 0.0f : static_cast<float>(frameDt), car);

        std::string message;
        const bool freshGesture = [&] {
            auto g = pipeline.newerGesture(gestureSeen);
            if (g) gesture = std::move(g);
            return g.has_value();
        }();
        if (gesture) {
            views.update(gesture->image, gesture->motion, gesture->view, toggles.mirrored);
            message = gesture->status;
        }
        if (const std::string lost = pipeline.inputMessage(); !lost.empty()) {
            if (lostNotice.empty()) {
                lostNotice = lost + ": the keyboard drives (the failsafe brakes until a key is used)";
                std::fprintf(stderr, "play: %s\n", lostNotice.c_str());
            }
            message = lostNotice;
        }
        if (snap.manual && message.empty()) message = "keyboard";
        if (calibration) {
            if (freshGesture) calibration->add(gesture->motion);
            if (calibration->complete()) {
                if (auto p = calibration->finish()) {
                    pipeline.setGestureSettings(p->applyTo(toggles.gestures));
                    const auto saved = saveProfile(*p, toggles.profilePath);
                    char buf[200];
                    std::snprintf(buf, sizeof buf, "calibrated: full lock %.0f / %.0f deg, zone borders %.2f / %.2f / %.2f face radii; ",
                                  static_cast<double>(p->wheel.fullLeftRad / kDegToRad), static_cast<double>(p->wheel.fullRightRad / kDegToRad),
                                  static_cast<double>(p->zoneBordersFaceRadii[0]), static_cast<double>(p->zoneBordersFaceRadii[1]),
                                  static_cast<double>(p->zoneBordersFaceRadii[2]));
                    std::string shapes = calibration->shapeReport();
                    if (!shapes.empty() && shapes.back() == '\n') shapes.pop_back();
                    say(saved ? buf + std::string("saved to ") + toggles.profilePath.string() + "; " + shapes : saved.error(), 10.0);
                } else {
                    say(p.error() + " (F2 to try again)", 8.0);
                }
                calibration.reset();
            } else {
                // The prompt of the step the player is in now, with the seconds left in it.
                const double t = calibration->elapsedS();
                message = "calibrating: follow the prompts (F2 again restarts)";
                if (const CalibrationPrompt* p = calibrationPromptAt(t)) {
                    char buf[200];
                    std::snprintf(buf, sizeof buf, "calibration: %s (%.0f s)", std::string(p->text).c_str(), std::ceil(p->endS - t));
                    message = buf;
                }
            }
        }
        if (!calibration && now < noticeUntil) message = notice;
        HudData hud = hudOf(snap, car, fps, paused, (*scene)->camera());
        hud.message = message;
        if (toggles.latency) hud.debugText = latencyText(pipeline.latency(), 30.0);
        if (debugDraw && snap.debug) (*scene)->debugLines().append(*snap.debug);
        const SceneOverlays* overlays = views.overlays(toggles.pictureInPicture, toggles.virtualPerson);
        SceneOverlays withPeer;
        PeerDisplay peerNow;
        if (peer || o.peerLink) {
            // The render thread may not touch the Simulation: the gap comes from the snapshot.
            const double t = snap.previous.timeS + (snap.current.timeS - snap.previous.timeS) * static_cast<double>(alpha);
            if (o.peerLink) {
                o.peerLink->sendOwn(snap.current, snap.lap, t);
                peerNow = o.peerLink->display(sim.track(), snap.lap, snap.where.s, snap.current.speedMps, t);
            } else {
                peer->deliverUntil(t);
                peerNow = peerDisplay(peer->car(), sim.track(), snap.lap, snap.where.s, snap.current.speedMps, t);
            }
            withPeer = overlays ? *overlays : SceneOverlays{};
            withPeer.peerCar = peerNow.visible ? &peerNow.car : nullptr;
            hud.peerLine = peerNow.hudLine;
            overlays = &withPeer;
        }
        const HudAction action = (*scene)->render(car, window.framebufferSize(), 0, &hud, static_cast<float>(frameDt), overlays);
        switch (action) {
            case HudAction::Resume:
                if (paused) togglePause();
                break;
            case HudAction::Reset:
                pipeline.requestReset();
                if (paused) togglePause();
                break;
            case HudAction::Quit: window.requestClose(); break;
            case HudAction::None: break;
        }
        window.present();
        if (o.maxFrames > 0 && ++frames >= o.maxFrames) window.requestClose();
    }
    pipeline.stop();
    std::printf("play: %d frames, %.1f simulated s, %.0f fps at the end\n", frames, sim.time(), static_cast<double>(fps));
    return 0;
}

}  // namespace hd
