#pragma once
// GestureDrive: drives the simulation from a GestureSource in simulated time, deterministically.
// Frame k is taken when the simulation reaches its timestamp t_k; the Controls the gestures make of
// it apply from t_k + pipelineDelayS until the next frame's controls take over. The same video (or
// the same demo) therefore gives the same telemetry, byte for byte, whatever the machine's speed.
//
// The delay stands in for what a live run spends between a photon and the simulation: a webcam
// delivers a frame about one frame interval after exposure, and tracking plus gestures take well
// under a millisecond (tools/bench/gesture_latency). Default 40 ms.

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/GestureSource.h"
#include "gesture/GestureControls.h"
#include "sim/Simulation.h"

namespace hd {

inline constexpr double kDefaultPipelineDelayS = 0.040;

struct GestureDriveSettings {
    double pipelineDelayS = kDefaultPipelineDelayS;  ///< frame timestamp to controls applied, s
    GestureSettings gestures;
    /// Called with every frame's motion as it is taken, before the controls of the tick then due
    /// (`--record-motion`). Empty: nothing is called.
    std::function<void(const MotionFrame&)> onFrame;
};

class GestureDrive {
public:
    GestureDrive(std::unique_ptr<GestureSource> source, const GestureDriveSettings& settings);

    /// The controls for the tick about to run at `sim.time()`, taking and tracking every frame due
    /// by then. std::nullopt once the input has ended (see endMessage()).
    std::optional<Controls> controlsFor(const Simulation& sim);

    const std::string& endMessage() const { return source_->endMessage(); }
    /// The last frame taken (image and motion); null before the first.
    const TrackedFrame* lastFrame() const { return last_ ? &*last_ : nullptr; }
    const GestureControls& gestures() const { return gestures_; }
    /// Hand-button events of frames taken during the last controlsFor() call.
    const std::vector<HandButtonEvent>& events() const { return events_; }
    std::int64_t framesTaken() const { return frames_; }
    GestureSource& source() { return *source_; }

private:
    struct Pending {
        double applyAtS;
        Controls controls;
    };
    std::unique_ptr<GestureSource> source_;
    GestureDriveSettings settings_;
    GestureControls gestures_;
    std::deque<Pending> pending_;
    Controls current_;
    std::optional<TrackedFrame> last_;
    std::vector<HandButtonEvent> events_;
    double lastFrameT_ = 0.0;
    std::int64_t frames_ = 0;
    bool ended_ = false;
};

}  // namespace hd
