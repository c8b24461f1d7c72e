#pragma once
// LivePipeline: the paper's threads for a live drive (a webcam, or a video or the demo shown in real
// time in the window).
//
//   capture     takes frames from the source, at the camera's pace (a video at its own frame rate,
//               the demo at its fps) -> LatestValue<CapturedFrame>
//   tracking    tracks the newest frame and reads the gestures -> LatestValue<GestureSample>
//   simulation  runs the fixed 240 Hz step on its own clock, applies the newest controls (the
//               gestures, or the keyboard or pad while one is used) and publishes a per-tick
//               SimSnapshot that rendering interpolates
//   rendering   the caller's thread (GLFW's main thread): takes snapshots, never the Simulation
//   network     (the network issue) subscribes to samples and snapshots the way rendering does
//
// Hand-overs are single-slot mailboxes (LatestValue): a frame that was not taken in time is
// dropped, never queued, so nothing adds lag. While the pipeline runs, the Simulation belongs to
// the simulation thread alone.
//
// A source that ends or fails (a webcam unplugged, a video that ends) is reported in one line; the
// gestures then see every part lost, so their failsafe centres the steering and brakes, and the
// keyboard drives as soon as a key is used.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/GestureSource.h"
#include "app/LatestValue.h"
#include "gesture/GestureControls.h"
#include "render/DebugLines.h"
#include "sim/Simulation.h"

namespace hd {

using LiveClock = std::chrono::steady_clock;

/// What the tracking thread made of one frame.
struct GestureSample {
    std::int64_t frame = 0;
    Controls controls;            ///< the gestures' controls
    GestureView view;             ///< for the overlay
    MotionFrame motion;
    cv::Mat image;                ///< the frame as captured (not written after publishing)
    std::string status;           ///< the gestures' one-line status ("left hand missing: braking")
    LiveClock::time_point capturedAt{};
    LiveClock::time_point trackedAt{};
    double trackMs = 0.0;
    bool fromFrame = true;        ///< false: made up after the source ended (nothing seen, for the failsafe)
};

/// The simulation after one tick, copied out for rendering.
struct SimSnapshot {
    CarState previous, current;   ///< the last two ticks' states (render interpolates between them)
    double dtS = 1.0 / 240.0;
    Controls applied;             ///< what the car actually used
    bool onTrack = true;
    int lap = 0;
    double lapTimeS = 0.0;
    std::optional<double> bestLapS;
    int checkpoint = 0, checkpointCount = 0;
    bool hasTrack = false;
    TrackProjection where;
    bool manual = false;          ///< the keyboard or pad drove this tick
    bool paused = false;
    LiveClock::time_point tickedAt{};  ///< wall time the tick ran
    /// The simulation's debug lines of this tick (wheel rays, velocity), when asked for with
    /// setDebugDraw(true); null otherwise.
    std::shared_ptr<const DebugLines> debug;
};

/// Stage latencies of the last gesture sample that reached the simulation, ms.
struct LiveLatency {
    double trackMs = 0.0;             ///< the tracker itself
    double captureToTrackedMs = 0.0;  ///< frame taken -> gestures read (waiting + tracking)
    double trackedToAppliedMs = 0.0;  ///< gestures read -> first tick that applied them
    double captureToAppliedMs = 0.0;  ///< the total
    std::int64_t framesCaptured = 0;
    std::int64_t framesTracked = 0;   ///< fewer than captured when frames were dropped
};

/// One gesture sample at the moment the simulation first applied it (for the latency benchmark
/// and logs: LiveLatency keeps only the last one).
struct LatencySample {
    std::int64_t frame = 0;               ///< the frame's index in its source (counts on after the source ended)
    bool fromFrame = true;                ///< false: a failsafe sample made up after the source ended
    double trackMs = 0.0;                 ///< the tracker itself, ms
    LiveClock::time_point capturedAt{};   ///< the frame was taken (for made-up samples: made up)
    LiveClock::time_point trackedAt{};    ///< the gestures were read
    LiveClock::time_point appliedAt{};    ///< the first simulation tick that used them began
};

struct LivePipelineSettings {
    GestureSettings gestures;
    double maxCatchUpS = 0.1;   ///< the simulation drops backlog beyond this (a stalled machine slows the game)
    /// Called on the simulation thread, outside the pipeline's lock, once per gesture sample when
    /// a tick first applies it (at most one call per tick; samples overwritten before any tick took
    /// them are never reported). It runs inside the tick, so it must be cheap (append to a
    /// reserved vector, under the observer's own mutex if another thread reads it while the
    /// pipeline runs). Empty: nothing is recorded.
    std::function<void(const LatencySample&)> onApplied;
    /// Called on the tracking thread for every tracked frame, before its sample is published, with
    /// the tracker's hand-shape events of that frame and the newest simulation snapshot (none
    /// before the first tick): `--osc` sends the frame's bundle here. Must be quick (a UDP send).
    std::function<void(const GestureSample&, const std::vector<ShapeEvent>&, const std::optional<SimSnapshot>&)> onTracked;
    /// Called on the simulation thread with a gesture sample's motion when a tick first applies it,
    /// just before that tick's step (`--record-motion`); the same rules as onApplied. Empty: none.
    std::function<void(const MotionFrame&)> onMotionApplied;
    /// Puts the car back on the track when a reset is requested, on the simulation thread between
    /// ticks (a DriveSession passes its own, which records it). Empty: Simulation::resetToTrack.
    std::function<void()> reset;
};

class LivePipeline {
public:
    /// `tick` advances the simulation by one tick (default: sim.step); `finished` ends the drive.
    LivePipeline(std::unique_ptr<GestureSource> source, Simulation& sim, const LivePipelineSettings& settings,
                 std::function<void(const Controls&)> tick = {}, std::function<bool()> finished = {});
    ~LivePipeline();  ///< stops and joins the threads
    LivePipeline(const LivePipeline&) = delete;
    LivePipeline& operator=(const LivePipeline&) = delete;

    void start();
    void stop();

    // ---- from the rendering thread --------------------------------------------------------
    /// Keyboard or pad controls while one is in use; std::nullopt hands back to the gestures.
    void setManualControls(std::optional<Controls> controls);
    void setPaused(bool paused) { paused_ = paused; }
    /// Whether snapshots carry the simulation's debug lines (F3).
    void setDebugDraw(bool on) { debugDraw_ = on; }
    /// New gesture settings (a fresh calibration); the tracking thread takes them at its next frame.
    void setGestureSettings(const GestureSettings& settings);
    void requestReset() { resetRequested_ = true; }
    std::optional<SimSnapshot> snapshot() const { return snapshots_.latest(); }
    std::optional<GestureSample> latestGesture() const { return samples_.latest(); }
    /// How many gesture samples were ever published.
    std::uint64_t gestureSerial() const { return samples_.serial(); }
    /// The newest gesture sample if it is newer than `seen` (sets `seen`), read with its serial in
    /// one go so that no sample is skipped or taken twice.
    std::optional<GestureSample> newerGesture(std::uint64_t& seen) const { return samples_.newer(seen); }
    /// Hand-button events since the last call.
    std::vector<HandButtonEvent> takeEvents();
    LiveLatency latency() const;
    /// One line once the source has ended or failed; empty while it runs.
    std::string inputMessage() const;
    bool finished() const { return finished_; }

private:
    void captureLoop();
    void trackingLoop();
    void simulationLoop();

    std::unique_ptr<GestureSource> source_;
    Simulation& sim_;
    LivePipelineSettings settings_;
    std::function<void(const Controls&)> tick_;
    std::function<bool()> finishedFn_;
    GestureControls gestures_;

    struct Taken {
        CapturedFrame frame;
        LiveClock::time_point at;  ///< wall time it was taken
    };
    LatestValue<Taken> frames_;
    LatestValue<GestureSample> samples_;
    LatestValue<SimSnapshot> snapshots_;

    std::atomic<bool> stop_{false}, paused_{false}, debugDraw_{false}, resetRequested_{false}, sourceEnded_{false}, finished_{false};
    mutable std::mutex mutex_;  ///< guards the fields below
    std::optional<Controls> manual_;
    std::optional<GestureSettings> newGestureSettings_;
    std::vector<HandButtonEvent> events_;
    LiveLatency latency_;
    std::string inputMessage_;
    std::thread capture_, tracking_, simulation_;
    bool started_ = false;
};

}  // namespace hd
