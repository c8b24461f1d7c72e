#include "app/GameLoop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <expected>
#include <memory>

#include <glm/gtc/quaternion.hpp>

#include "app/VideoRecorder.h"
#include "input/GamepadMapping.h"
#include "input/KeyboardDriver.h"
#include "platform/GlfwWindow.h"
#include "render/EglContext.h"
#include "render/GameScene.h"
#include "render/ImageIo.h"
#include "render/TrackMesh.h"
#include "sim/Autopilot.h"
#include "sim/FixedTimestep.h"

namespace hd {

namespace {

HudData hudFor(const Simulation& sim, const CarState& car, const Controls& applied, float fps, bool paused, CameraMode cam) {
    HudData h;
    h.speedKmh = car.speedMps * 3.6f;
    h.zone = displayedZone(applied);
    h.steer = car.steerInput;
    h.gear = car.gear;
    h.fps = fps;
    h.paused = paused;
    h.camera = cam;
    if (sim.track()) {
        const LapTimer& laps = sim.laps();
        h.lap = std::max(laps.lap(), 1);
        h.lapTimeS = laps.lapTime(sim.time());
        h.bestLapS = laps.bestLap();
        h.checkpointCount = static_cast<int>(sim.track()->checkpoints().size());
        h.checkpoint = static_cast<int>(laps.nextCheckpoint());
        if (laps.lap() == 0) h.message = "drive over the start line to start the clock";
        else if (!sim.trackStatus().onTrack) h.message = "off track";
    }
    return h;
}

/// `extras` with the --peer link or the --peer-replay ghost as its peer when it has none (`ghost`
/// holds the ghost). The link also sends the own car each time the peer is drawn.
FrameExtras withGhost(const FrameExtras& extras, const GameOptions& o, const Simulation& sim, std::optional<PeerGhost>& ghost) {
    FrameExtras e = extras;
    if (e.peer) return e;
    if (o.peerLink) {
        e.peer = [&sim, link = o.peerLink](double t) {
            link->sendOwn(sim.car(), sim.laps().lap(), t);
            return link->display(sim, t);
        };
        return e;
    }
    if (!o.peerReplay) return e;
    ghost.emplace(o.peerReplay);
    e.peer = [&sim, g = &*ghost](double t) { return g->at(sim, t); };
    return e;
}

/// The frame's overlays with the peer car added when `extras` has one: `peer` and `scratch` hold
/// what the returned pointer refers to; the HUD gets the peer's line.
const SceneOverlays* withPeer(const FrameExtras& extras, double timeS, HudData& hud, PeerDisplay& peer, SceneOverlays& scratch) {
    const SceneOverlays* base = extras.overlays ? extras.overlays() : nullptr;
    if (!extras.peer) return base;
    peer = extras.peer(timeS);
    scratch = base ? *base : SceneOverlays{};
    scratch.peerCar = peer.visible ? &peer.car : nullptr;
    hud.peerLine = peer.hudLine;
    return &scratch;
}

}  // namespace

// The world model: the committed .glb for the track if there is one, else built now from the same
// Track data (a new track file needs no generator run).
std::expected<std::unique_ptr<GameScene>, std::string> makeScene(const GameOptions& o, const Simulation& sim,
                                                                 GLFWwindow* window) {
    GameSceneSettings s;
    s.dataDir = o.dataDir;
    s.window = window;
    s.hud = o.hud;
    s.render.msaaSamples = o.msaaSamples;
    // Recorded frames keep full resolution; a window on a software renderer trades sharpness for a
    // usable frame rate.
    s.render.renderScale = o.renderScale > 0.0f ? o.renderScale : (window ? -1.0f : 1.0f);
    ModelData built;
    if (const Track* t = sim.track()) {
        const auto glb = o.dataDir / "assets/models" / ("track_" + o.trackName + ".glb");
        std::error_code ec;
        if (std::filesystem::exists(glb, ec)) {
            s.trackModel = glb;
        } else {
            built = buildTrackModel(*t);
            s.trackData = &built;
        }
    }
    auto scene = GameScene::create(s);
    if (!scene) return std::unexpected(scene.error());
    for (const auto& w : (*scene)->warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
    (*scene)->setCamera(o.camera);
    (*scene)->snapCamera(sim.car());
    return scene;
}

std::expected<std::unique_ptr<GlfwWindow>, std::string> openGameWindow(const GameOptions& o, const Simulation& sim) {
    WindowSettings ws;
    ws.width = o.width;
    ws.height = o.height;
    ws.vsync = o.vsync;
    ws.fullscreen = o.fullscreen;
    ws.title = sim.track() ? "HandDrive - " + sim.track()->name() : "HandDrive";
    return GlfwWindow::create(ws);
}

ManualInput manualControls(GlfwWindow& window, KeyboardDriver& keyboard, const InputConfig& input, float dtS, float speedMps) {
    const DriveKeys keys = window.driveKeys();
    ManualInput m{keyboard.update(keys, dtS, speedMps), false};
    if (auto pad = window.gamepad()) {
        const Controls g = mapGamepad(*pad, input.gamepad);
        // The pad takes over while it is being used; the keyboard otherwise.
        if (std::fabs(g.steer) > 0.0f || g.throttle > 0.0f || g.brake > 0.0f || g.reverse) return {g, true};
    }
    // A released steering key still centres the wheel through the keyboard's ramp.
    m.inUse = keys.left || keys.right || keys.throttle || keys.back || keys.handbrake || std::fabs(keyboard.steer()) > 0.0f;
    return m;
}

namespace {

float alphaBetween(const Simulation& sim, double t) {
    const double dt = sim.dt();
    const double prevT = sim.time() - dt;
    return static_cast<float>(std::clamp((t - prevT) / dt, 0.0, 1.0));
}

}  // namespace

std::expected<std::pair<double, std::filesystem::path>, std::string> parseScreenshotSpec(const std::string& spec) {
    const auto colon = spec.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 >= spec.size())
        return std::unexpected("--screenshot '" + spec + "': expected T:FILE.png (T = simulated seconds)");
    char* end = nullptr;
    const std::string t = spec.substr(0, colon);
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !std::isfinite(v) || v < 0.0)
        return std::unexpected("--screenshot '" + spec + "': '" + t + "' is not a time >= 0 in seconds");
    return std::make_pair(v, std::filesystem::path(spec.substr(colon + 1)));
}

ControlPlanner autopilotPlanner(const Simulation& sim) {
    auto pilot = std::make_shared<Autopilot>(*sim.track(), sim.settings().car);
    return [pilot](const Simulation& s) { return pilot->drive(s.car(), s.trackStatus().projection); };
}

int runRenderedDrive(const GameOptions& o, Simulation& sim, const ControlPlanner& planner, const TickFunction& tick,
                     const FinishedFunction& finished, const FrameExtras& given) {
    std::optional<PeerGhost> ghost;
    const FrameExtras extras = withGhost(given, o, sim, ghost);
    auto ctx = EglContext::create(o.width, o.height);
    if (!ctx) {
        std::fprintf(stderr, "drive: %s\n", ctx.error().c_str());
        return 1;
    }
    auto scene = makeScene(o, sim, nullptr);
    if (!scene) {
        std::fprintf(stderr, "drive: %s\n", scene.error().c_str());
        return 1;
    }
    std::unique_ptr<VideoRecorder> video;
    if (o.video) {
        auto v = VideoRecorder::open(*o.video, o.width, o.height, o.videoFps);
        if (!v) {
            std::fprintf(stderr, "drive: %s\n", v.error().c_str());
            return 1;
        }
        video = std::move(*v);
    }
    auto shots = o.screenshots;
    std::sort(shots.begin(), shots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t nextShot = 0;
    long long nextFrame = 0;
    const double frameDt = o.videoFps > 0.0 ? 1.0 / o.videoFps : 1.0;
    double lastHudT = 0.0;
    ImageData img;
    SceneOverlays peerOverlays;
    auto step = [&](const Controls& c) {
        if (tick) tick(c);
        else sim.step(c);
    };
    auto renderAt = [&](double t) {
        const CarState car = interpolate(sim.previousCar(), sim.car(), alphaBetween(sim, t));
        HudData hud = hudFor(sim, car, sim.appliedControls(), static_cast<float>(o.videoFps), false, (*scene)->camera());
        if (extras.message)
            if (std::string m = extras.message(); !m.empty()) hud.message = m;
        if (o.debugDraw) sim.drawDebug((*scene)->debugLines());
        PeerDisplay peer;
        const SceneOverlays* overlays = withPeer(extras, t, hud, peer, peerOverlays);
        (*scene)->render(car, ctx->get()->framebufferSize(), ctx->get()->targetFramebuffer(), o.hud ? &hud : nullptr,
                         static_cast<float>(std::max(t - lastHudT, 1e-3)), overlays);
        lastHudT = t;
        ctx->get()->readPixels(img);
    };
    const double endT = o.durationS > 0.0 ? o.durationS : 1e9;
    int rc = 0;
    // Frames due at t = 0 show the start state.
    while (true) {
        const double now = sim.time();
        while (video && static_cast<double>(nextFrame) * frameDt <= now + 1e-9) {
            renderAt(static_cast<double>(nextFrame) * frameDt);
            if (auto r = video->write(img); !r) {
                std::fprintf(stderr, "drive: %s\n", r.error().c_str());
                return 1;
            }
            ++nextFrame;
        }
        while (nextShot < shots.size() && shots[nextShot].first <= now + 1e-9) {
            renderAt(shots[nextShot].first);
            if (auto r = writePng(img, shots[nextShot].second); !r) {
                std::fprintf(stderr, "drive: %s\n", r.error().c_str());
                rc = 1;
            } else {
                std::printf("drive: t=%.2f s -> %s\n", shots[nextShot].first, shots[nextShot].second.string().c_str());
            }
            ++nextShot;
        }
        if (now >= endT - 1e-9 || (finished && finished())) break;
        step(planner ? planner(sim) : Controls{});
        (*scene)->updateCamera(static_cast<float>(sim.dt()), sim.car());
    }
    for (; nextShot < shots.size(); ++nextShot)
        std::fprintf(stderr, "drive: screenshot at t=%.2f s not taken: the drive ended at %.2f s\n", shots[nextShot].first, sim.time());
    if (video) std::printf("drive: wrote %s (%d frames at %.1f fps of simulated time)\n", o.video->string().c_str(), video->framesWritten(), o.videoFps);
    return rc;
}

int runWindowedGame(const GameOptions& o, Simulation& sim, const ControlPlanner& planner, const TickFunction& tick,
                    const FinishedFunction& finished, const FrameExtras& given) {
    std::optional<PeerGhost> ghost;
    const FrameExtras extras = withGhost(given, o, sim, ghost);
    auto win = openGameWindow(o, sim);
    if (!win) {
        std::fprintf(stderr, "play: %s\n", win.error().c_str());
        return 1;
    }
    GlfwWindow& window = **win;
    auto scene = makeScene(o, sim, window.handle());
    if (!scene) {
        std::fprintf(stderr, "play: %s\n", scene.error().c_str());
        return 1;
    }
    window.setKeyBindings(o.input.keys);
    KeyboardDriver keyboard(o.input.keyboard);
    bool paused = false;
    bool debugDraw = o.debugDraw;
    // At most this many ticks per frame: a slow frame slows the game down rather than making the
    // physics take a bigger step (or spiral into ever more catch-up).
    FixedTimestep clock(sim.dt(), std::max(1, static_cast<int>(std::ceil(0.1 / sim.dt()))));
    double last = window.timeS();
    float fps = 60.0f;
    int frames = 0;
    Controls live;
    SceneOverlays peerOverlays;
    auto reset = [&] {
        sim.resetToTrack();
        keyboard.reset();
        (*scene)->snapCamera(sim.car());
        clock.reset();
    };
    while (!window.shouldClose()) {
        for (GameKey k : window.pollEvents()) {
            switch (k) {
                case GameKey::Quit: window.requestClose(); break;
                case GameKey::Pause: paused = !paused; break;
                case GameKey::Reset: reset(); break;
                case GameKey::Camera: (*scene)->cycleCamera(); break;
                case GameKey::Fullscreen: window.toggleFullscreen(); break;
                case GameKey::DebugDraw: debugDraw = !debugDraw; break;
                case GameKey::PictureInPicture:
                case GameKey::VirtualPerson:
                case GameKey::Latency:
                case GameKey::Calibrate: break;  // the tracking views and calibration belong to the gesture game (LiveGame)
            }
        }
        const double now = window.timeS();
        const double frameDt = std::clamp(now - last, 0.0, 0.25);
        last = now;
        if (frameDt > 0.0) fps = fps + (static_cast<float>(1.0 / frameDt) - fps) * 0.05f;

        if (!paused && !(finished && finished())) {
            if (planner) {
                live = Controls{};
            } else {
                live = manualControls(window, keyboard, o.input, static_cast<float>(frameDt), sim.car().speedMps).controls;
            }
            const int ticks = clock.advance(frameDt);
            for (int i = 0; i < ticks; ++i) {
                const Controls c = planner ? planner(sim) : live;
                if (tick) tick(c);
                else sim.step(c);
            }
        }
        const float alpha = static_cast<float>(std::clamp(clock.alpha(), 0.0, 1.0));
        const CarState car = interpolate(sim.previousCar(), sim.car(), alpha);
        (*scene)->updateCamera(paused ? 0.0f : static_cast<float>(frameDt), car);
        HudData hud = hudFor(sim, car, sim.appliedControls(), fps, paused, (*scene)->camera());
        if (extras.message)
            if (std::string m = extras.message(); !m.empty()) hud.message = m;
        if (debugDraw) sim.drawDebug((*scene)->debugLines());
        // The peer at the interpolated moment shown, like the player's car.
        PeerDisplay peer;
        const SceneOverlays* overlays = withPeer(extras, sim.time() - sim.dt() * (1.0 - static_cast<double>(alpha)), hud, peer, peerOverlays);
        const HudAction action = (*scene)->render(car, window.framebufferSize(), 0, &hud, static_cast<float>(frameDt), overlays);
        switch (action) {
            case HudAction::Resume: paused = false; break;
            case HudAction::Reset: reset(); paused = false; break;
            case HudAction::Quit: window.requestClose(); break;
            case HudAction::None: break;
        }
        window.present();
        if (o.maxFrames > 0 && ++frames >= o.maxFrames) window.requestClose();
    }
    std::printf("play: %d frames, %.1f simulated s, %.0f fps at the end\n", frames, sim.time(), static_cast<double>(fps));
    return 0;
}

}  // namespace hd
