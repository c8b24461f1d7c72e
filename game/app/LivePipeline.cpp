#include "app/LivePipeline.h"

#include <algorithm>
#include <cmath>

namespace hd {

namespace {

using namespace std::chrono_literals;

double msBetween(LiveClock::time_point a, LiveClock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

/// A frame in which nothing is seen: fed to the gestures once the source is gone, so their
/// failsafe (steering to centre, then brake) runs exactly as for a person who left the picture.
MotionFrame nothingSeen(std::int64_t index, double timeS) {
    MotionFrame m;
    m.frameIndex = index;
    m.timeS = timeS;
    for (PartId p : kAllParts) m[p].part = p;
    return m;
}

}  // namespace

LivePipeline::LivePipeline(std::unique_ptr<GestureSource> source, Simulation& sim, const LivePipelineSettings& settings,
                           std::function<void(const Controls&)> tick, std::function<bool()> finished)
    : source_(std::move(source)),
      sim_(sim),
      settings_(settings),
      tick_(std::move(tick)),
      finishedFn_(std::move(finished)),
      gestures_(settings.gestures) {}

LivePipeline::~LivePipeline() { stop(); }

void LivePipeline::start() {
    if (started_) return;
    started_ = true;
    // The first snapshot exists before any thread runs, so the renderer always has a car to draw.
    SimSnapshot s;
    s.previous = s.current = sim_.car();
    s.dtS = sim_.dt();
    s.tickedAt = LiveClock::now();
    snapshots_.publish(s);
    simulation_ = std::thread(&LivePipeline::simulationLoop, this);
    tracking_ = std::thread(&LivePipeline::trackingLoop, this);
    capture_ = std::thread(&LivePipeline::captureLoop, this);
}

void LivePipeline::stop() {
    stop_ = true;
    frames_.close();
    samples_.close();
    for (std::thread* t : {&capture_, &tracking_, &simulation_})
        if (t->joinable()) t->join();
}

void LivePipeline::setManualControls(std::optional<Controls> controls) {
    std::lock_guard lock(mutex_);
    manual_ = controls;
}

void LivePipeline::setGestureSettings(const GestureSettings& settings) {
    std::lock_guard lock(mutex_);
    newGestureSettings_ = settings;
}

std::vector<HandButtonEvent> LivePipeline::takeEvents() {
    std::lock_guard lock(mutex_);
    return std::exchange(events_, {});
}

LiveLatency LivePipeline::latency() const {
    std::lock_guard lock(mutex_);
    return latency_;
}

std::string LivePipeline::inputMessage() const {
    std::lock_guard lock(mutex_);
    return inputMessage_;
}

// ---------------------------------------------------------------------------------------------
// Capture: the only thread that touches the camera, the video or the demo driver.
// ---------------------------------------------------------------------------------------------
void LivePipeline::captureLoop() {
    const bool paced = source_->spec().kind != InputSpec::Kind::Camera;  // a camera paces itself
    const double fps = std::max(1.0, source_->fps());
    const auto start = LiveClock::now();
    std::int64_t n = 0;
    while (!stop_) {
        if (paced) {
            // A video plays at its own frame rate, the demo at its fps, from the moment the drive starts.
            std::this_thread::sleep_until(start + std::chrono::duration_cast<LiveClock::duration>(std::chrono::duration<double>(
                                                      static_cast<double>(n) / fps)));
            if (stop_) break;
        }
        const auto snap = snapshots_.latest();
        auto f = source_->capture(snap ? snap->current : CarState{}, snap ? snap->where : TrackProjection{});
        const auto takenAt = LiveClock::now();
        if (!f) {
            {
                std::lock_guard lock(mutex_);
                inputMessage_ = source_->endMessage();
            }
            sourceEnded_ = true;
            break;
        }
        {
            // Counted before it is published: the tracking thread may take it (and count it
            // tracked) the moment it is, and tracked must never read more than captured.
            std::lock_guard lock(mutex_);
            ++latency_.framesCaptured;
        }
        frames_.publish({std::move(*f), takenAt});
        ++n;
    }
}

// ---------------------------------------------------------------------------------------------
// Tracking: the only thread that touches the tracker and the gestures.
// ---------------------------------------------------------------------------------------------
void LivePipeline::trackingLoop() {
    std::uint64_t seen = 0;
    double lastT = -1.0;
    std::int64_t lostIndex = 0;
    while (!stop_) {
        const double interval = 1.0 / std::max(1.0, source_->fps());
        auto f = frames_.waitNewer(seen, std::chrono::milliseconds(static_cast<int>(std::ceil(1000.0 * interval))));
        GestureSample s;
        if (f) {
            const auto takenAt = f->at;
            TrackedFrame t = source_->track(std::move(f->frame));
            s.frame = t.motion.frameIndex;
            s.capturedAt = takenAt;
            s.trackMs = t.trackMs;
            s.image = std::move(t.image);
            s.motion = std::move(t.motion);
            lostIndex = s.frame + 1;
        } else if (sourceEnded_) {
            // No more frames: time goes on for the failsafe at the source's own rate.
            s.frame = lostIndex++;
            s.motion = nothingSeen(s.frame, lastT < 0.0 ? 0.0 : lastT + interval);
            s.capturedAt = LiveClock::now();
            s.fromFrame = false;
        } else {
            continue;  // the camera is slow this once
        }
        {
            std::lock_guard lock(mutex_);
            if (newGestureSettings_) gestures_ = GestureControls(*std::exchange(newGestureSettings_, std::nullopt));
        }
        const double dt = lastT < 0.0 ? 0.0 : s.motion.timeS - lastT;
        lastT = s.motion.timeS;
        const auto snap = snapshots_.latest();
        s.controls = gestures_.update(s.motion, dt, snap ? snap->current.speedMps : 0.0f);
        s.view = gestures_.view();
        s.status = gestures_.status();
        s.trackedAt = LiveClock::now();
        {
            std::lock_guard lock(mutex_);
            events_.insert(events_.end(), gestures_.events().begin(), gestures_.events().end());
            if (f) ++latency_.framesTracked;
        }
        if (settings_.onTracked && f) settings_.onTracked(s, source_->tracker().shapeEvents(), snap);
        samples_.publish(std::move(s));
    }
}

// ---------------------------------------------------------------------------------------------
// Simulation: the only thread that touches the Simulation while the pipeline runs.
// ---------------------------------------------------------------------------------------------
void LivePipeline::simulationLoop() {
    const double dt = sim_.dt();
    const auto tickDuration = std::chrono::duration_cast<LiveClock::duration>(std::chrono::duration<double>(dt));
    auto due = LiveClock::now();
    std::uint64_t appliedSerial = 0;
    Controls gestureControls;
    gestureControls.zone = PedalZone::Neutral;  // until the first gestures: hold still
    const int maxTicks = std::max(1, static_cast<int>(std::ceil(settings_.maxCatchUpS / dt)));
    while (!stop_) {
        std::this_thread::sleep_until(due);
        if (stop_) break;
        const auto now = LiveClock::now();
        if (paused_) {
            due = now + tickDuration;
            SimSnapshot s = *snapshots_.latest();
            s.paused = true;
            s.tickedAt = now;
            snapshots_.publish(s);
            continue;
        }
        if (resetRequested_.exchange(false)) {
            if (settings_.reset) settings_.reset();
            else sim_.resetToTrack();
        }
        int ticks = 0;
        SimSnapshot snap;
        while (due <= now && ticks < maxTicks) {
            // The newest gestures; the keyboard or pad while one is in use.
            // newer() reads sample and serial together: reading them apart could mark a sample
            // published in between as applied while applying the one before it.
            if (auto g = samples_.newer(appliedSerial)) {
                gestureControls = g->controls;
                const auto appliedAt = LiveClock::now();
                {
                    std::lock_guard lock(mutex_);
                    latency_.trackMs = g->trackMs;
                    latency_.captureToTrackedMs = msBetween(g->capturedAt, g->trackedAt);
                    latency_.trackedToAppliedMs = msBetween(g->trackedAt, appliedAt);
                    latency_.captureToAppliedMs = msBetween(g->capturedAt, appliedAt);
                }
                if (settings_.onApplied)
                    settings_.onApplied(LatencySample{g->frame, g->fromFrame, g->trackMs, g->capturedAt, g->trackedAt, appliedAt});
                if (settings_.onMotionApplied) settings_.onMotionApplied(g->motion);
            }
            std::optional<Controls> manual;
            {
                std::lock_guard lock(mutex_);
                manual = manual_;
            }
            const Controls c = manual ? *manual : gestureControls;
            if (tick_) tick_(c);
            else sim_.step(c);
            snap.manual = manual.has_value();
            due += tickDuration;
            ++ticks;
        }
        if (ticks == maxTicks && due <= now) due = now;  // drop the backlog: the game slows down rather than spiral
        snap.previous = sim_.previousCar();
        snap.current = sim_.car();
        snap.dtS = dt;
        snap.applied = sim_.appliedControls();
        snap.onTrack = sim_.trackStatus().onTrack;
        snap.where = sim_.trackStatus().projection;
        snap.hasTrack = sim_.track() != nullptr;
        if (const Track* t = sim_.track()) {
            const LapTimer& laps = sim_.laps();
            snap.lap = laps.lap();
            snap.lapTimeS = laps.lapTime(sim_.time());
            snap.bestLapS = laps.bestLap();
            snap.checkpoint = static_cast<int>(laps.nextCheckpoint());
            snap.checkpointCount = static_cast<int>(t->checkpoints().size());
        }
        if (debugDraw_) {
            auto lines = std::make_shared<DebugLines>();
            sim_.drawDebug(*lines);
            snap.debug = std::move(lines);
        }
        snap.tickedAt = LiveClock::now();
        snapshots_.publish(snap);
        if (finishedFn_ && finishedFn_()) {
            finished_ = true;
            break;
        }
    }
}

}  // namespace hd
