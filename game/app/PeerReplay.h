#pragma once
// PeerReplay and PeerDisplay: the consumer side of the shared world without a network.
//
// PeerReplay plays another drive's telemetry CSV (game/sim/Telemetry.h; `drive --telemetry`,
// `replay --telemetry`), or a motion recording replayed, as the peer's stream: one PeerCarSample per packet interval of its
// simulated time (default 30 Hz), "received" at that same local time plus a fixed latency. Fed to a
// PeerCar, it is a ghost car, and the stand-in for the network in tests (`--peer-replay FILE`).
//
// peerDisplay turns a PeerCar into what the scene and the HUD show at a local time: the car's pose
// as a CarState, the peer's lap and the time gap between the cars along this simulation's circuit.
// The network receiver is wired the same way: fill PeerCarSample, PeerCar::receive, peerDisplay.

#include <expected>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/MotionRecording.h"
#include "sim/PeerCar.h"
#include "sim/Simulation.h"

namespace hd {

class PeerReplay {
public:
    /// Reads a telemetry CSV; the error is one line naming the file, the line and the field.
    /// `packetIntervalS`: seconds of its time between samples (0 = every row); `latencyS`: added to
    /// each sample's receive time.
    static std::expected<PeerReplay, std::string> load(const std::filesystem::path& file, double packetIntervalS = 1.0 / 30.0,
                                                       double latencyS = 0.0);
    /// Same, from text; `name` is used in error messages.
    static std::expected<PeerReplay, std::string> fromText(std::string_view text, std::string_view name, double packetIntervalS = 1.0 / 30.0,
                                                           double latencyS = 0.0);

    /// A motion recording (MOTION_RECORDING.md) replayed headless into its own simulation, sampled
    /// the same way; the track and car come from `dataDir` and the header. Damage ends it early.
    static std::expected<PeerReplay, std::string> fromRecording(const MotionRecording& recording, const std::filesystem::path& dataDir,
                                                                double packetIntervalS = 1.0 / 30.0, double latencyS = 0.0);

    /// By receive time.
    const std::vector<PeerCarSample>& samples() const { return samples_; }

private:
    std::vector<PeerCarSample> samples_;
};

/// A telemetry CSV (PeerReplay::load) or a motion recording (fromRecording, told by its first line),
/// shared (the game loops and the summary read the same samples).
std::expected<std::shared_ptr<const PeerReplay>, std::string> loadPeerReplay(const std::filesystem::path& file, const std::filesystem::path& dataDir);

/// What the scene and the HUD show of the peer at one moment.
struct PeerDisplay {
    PeerPose pose;
    bool visible = false;          ///< a pose exists (something was received)
    CarState car;                  ///< position and orientation (yaw only) of the pose, for the scene
    std::optional<double> gapS;    ///< + = the peer is ahead, s; none without a circuit or data
    std::string hudLine;           ///< peerHudLine(pose, gapS)
};

/// The peer at local time `localTimeS` against `own` (its car, lap and circuit; the gap needs a track).
PeerDisplay peerDisplay(const PeerCar& peer, const Simulation& own, double localTimeS);
/// Same from a copy of the own car's standing (the live game's SimSnapshot: lap, projection s, speed),
/// for threads that may not touch the Simulation; `track` null = no gap.
PeerDisplay peerDisplay(const PeerCar& peer, const Track* track, int ownLap, double ownS, float ownSpeedMps, double localTimeS);

/// A PeerReplay played into a PeerCar as local (simulated) time goes on: the ghost car.
class PeerGhost {
public:
    explicit PeerGhost(std::shared_ptr<const PeerReplay> replay, PeerCarSettings settings = {})
        : replay_(std::move(replay)), car_(settings) {}
    /// Delivers the samples received by `localTimeS` (times only go forwards).
    void deliverUntil(double localTimeS);
    /// deliverUntil, then the display against `own`.
    PeerDisplay at(const Simulation& own, double localTimeS);
    const PeerCar& car() const { return car_; }
    const PeerReplay& replay() const { return *replay_; }

private:
    std::shared_ptr<const PeerReplay> replay_;
    PeerCar car_;
    std::size_t next_ = 0;
};

}  // namespace hd

namespace hd {
/// The peer's HUD line at the end of a drive without pictures, for its summary: "peer: lap 2, -0.1 s".
std::string peerSummaryLine(std::shared_ptr<const PeerReplay> replay, const Simulation& own);
}  // namespace hd
