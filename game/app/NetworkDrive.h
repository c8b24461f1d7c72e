#pragma once
// NetworkDrive: HandDrive over OSC (game/net) in the application. Receiving: `--input osc:PORT`
// drives the car from another HandDrive (its controls, or its tracked motion read by the local
// gestures) or from any OSC tool sending /handdrive/controls, in real time, with the network
// failsafe (RemoteControls). Sending: `--osc HOST:PORT` turns a tracked frame, the controls and the
// car into the frame's bundle.

#include <expected>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/types.hpp>

#include "gesture/GestureControls.h"
#include "net/OscReceiver.h"
#include "net/OscSender.h"
#include "net/RemoteControls.h"
#include "sim/Simulation.h"

namespace hd {

class DriveSession;
struct GestureSetup;
struct GestureArgs;
struct GameOptions;

/// What the receiver holds, turned into the Controls of one tick. A received /handdrive/controls
/// is applied as it is; a stream with motion but no controls (`handdrive track --osc`) goes through
/// the local gestures; either way the failsafe takes over when the sender is silent.
class NetworkControls {
public:
    NetworkControls(const OscReceiver& receiver, const GestureSettings& gestures, RemoteFailsafeSettings failsafe = {});
    /// Controls for a tick at `now`; `speedMps` is the car's (for the gestures' speed-sensitive lock).
    Controls controlsFor(NetClock::time_point now, float speedMps);
    /// One line for the HUD while the sender is silent ("network: no packets for 0.6 s: braking"),
    /// else the receiver's counts once something was ignored; empty otherwise.
    std::string message() const;
    RemoteControls::Link link() const { return remote_.link(); }
    const RemoteControls& remote() const { return remote_; }

private:
    const OscReceiver& receiver_;
    GestureControls gestures_;
    RemoteControls remote_;
    std::uint64_t controlsSeen_ = 0, motionSeen_ = 0;
    std::optional<NetClock::time_point> lastControlsAt_;
    std::optional<double> lastMotionT_;
};

/// The bundle of one frame for `--osc`: `motion` with the game's controls and car.
OscFrame oscFrameOf(const MotionFrame& motion, cv::Size image, const Controls& controls, const Simulation& sim);
/// The same from a copy of the car (threads that do not own the Simulation).
OscFrame oscFrameOf(const MotionFrame& motion, cv::Size image, const Controls& controls, const CarState& car, int lap);
/// The same for a drive without tracking (script, autopilot): every part Lost, frame time = sim time.
OscFrame oscFrameOf(std::int64_t index, const Controls& controls, const Simulation& sim);

/// Opens `--osc HOST:PORT` if given (null if empty); the error is one line naming it.
std::expected<std::unique_ptr<OscSender>, std::string> openOscSender(const std::string& hostPort);

/// `--input osc:PORT`: binds (to `args.oscBind`, loopback by default), says where it listens, and
/// drives `session` in real time until it finishes: in a window when `window`, else headless.
/// Prints the summary with the receiver's counts; returns the exit code.
int runNetworkDrive(const char* command, DriveSession& session, const GestureSetup& setup, const GestureArgs& args,
                    const GameOptions& game, bool window);

}  // namespace hd
