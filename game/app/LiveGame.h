#pragma once
// LiveGame: the gesture game in a window. The LivePipeline's threads capture, track and simulate;
// this loop (GLFW's main thread) renders the newest snapshot, interpolated, with the camera
// picture-in-picture (F4) and the virtual person (F5), a latency overlay (F6), and lets the
// keyboard or a gamepad take over while one is used. Hand-shape buttons (controls.json
// "hand_buttons") change the camera, reset the car or pause.

#include <filesystem>
#include <string>

#include "app/GameLoop.h"
#include "app/LivePipeline.h"

namespace hd {

struct TrackingToggles {
    bool pictureInPicture = true;  ///< F4
    bool virtualPerson = true;     ///< F5
    bool latency = false;          ///< F6: each stage's latency, capture to controls applied
    bool mirrored = false;         ///< the camera image is a selfie view (for the virtual person's arms)
    /// F2 runs the guided calibration; on success the profile is stored here and used at once.
    /// Empty = calibration not offered (the demo driver).
    std::filesystem::path profilePath;
    /// Say at the start that no calibration exists yet (first start) and how to run it.
    bool offerCalibration = false;
    GestureSettings gestures;      ///< what a new profile is applied over
};

/// Runs the window until it is closed or the drive finishes. `sim` must be the pipeline's
/// simulation; the pipeline is started here and stopped before returning.
int runLiveGame(const GameOptions& options, Simulation& sim, LivePipeline& pipeline, TrackingToggles toggles);

/// The latency overlay's text: each stage in ms and as a share of one frame interval at `fps`.
std::string latencyText(const LiveLatency& latency, double fps);

}  // namespace hd
