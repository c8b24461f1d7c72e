#pragma once
// PeerCar: the other car of a shared world, as this instance sees it: built from the peer's
// car-state messages as they arrive (the network, or a recorded drive played as a ghost), and
// posed at a local time the way game netcode does it:
//
//  - rendered a fixed delay in the past (interpolationDelayS, default 100 ms), interpolated between
//    the two samples around that moment, so jitter and a lost packet do not show;
//  - when the samples run out (packets late), extrapolated from the last one's speed and heading
//    for at most maxExtrapolationS (default 250 ms), then held there and marked stale.
//
// The input is one plain struct, PeerCarSample, so any transport can feed it: the network receiver
// fills one per message (sequence number, the sender's time tag, the local receive time, position,
// yaw, speed, lap) and calls receive(). Samples with an older or repeated sequence number are
// ignored. No clock is read: every time is pushed in.
//
// Clocks: the sender's time tag (its simulation time) and the local receive time are on different
// clocks. The offset between them is taken as the smallest (received - sent) seen, the least delayed
// packet, so the rendered moment follows the sender's own time base without jitter.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

namespace hd {

/// One car-state message from the peer.
struct PeerCarSample {
    std::uint32_t sequence = 0;     ///< the sender's message counter; higher = newer
    double sentTimeS = 0.0;         ///< the sender's time tag: its simulation time when it sent this, s
    double receivedTimeS = 0.0;     ///< local time it arrived, s (the clock poseAt() is asked on)
    glm::vec3 position{0.0f};       ///< chassis centre, world frame, m (CarState::position)
    float yawRad = 0.0f;            ///< heading, radians (CarState::yawRad: 0 faces +Z, +pi/2 faces +X)
    float speedMps = 0.0f;          ///< signed forward speed, m/s (< 0 reversing)
    int lap = 0;                    ///< the sender's LapTimer::lap(): 0 before the line, then 1, 2, ...
};

struct PeerCarSettings {
    double interpolationDelayS = 0.100;  ///< how far in the past the peer is shown, s
    double maxExtrapolationS = 0.250;    ///< how far beyond the last sample it is predicted, s
    std::size_t historySamples = 64;     ///< samples kept (at 30 Hz about 2 s)
};

enum class PeerStatus : std::uint8_t {
    NoData,        ///< nothing received yet
    Interpolated,  ///< between two samples (or before the first: held at it)
    Extrapolated,  ///< beyond the last sample, within maxExtrapolationS
    Stale,         ///< beyond it: held where extrapolation stopped
};

/// "no data", "interpolated", "extrapolated", "stale".
std::string_view toString(PeerStatus status);

/// The peer car at one moment.
struct PeerPose {
    PeerStatus status = PeerStatus::NoData;
    glm::vec3 position{0.0f};  ///< world frame, m
    float yawRad = 0.0f;       ///< radians
    float speedMps = 0.0f;     ///< signed forward speed, m/s
    int lap = 0;               ///< the lap of the sample at or before this moment
    double senderTimeS = 0.0;  ///< the moment shown, on the sender's clock, s
    double lateS = 0.0;        ///< how far beyond the last sample the moment is, s (0 unless extrapolated or stale)
};

class PeerCar {
public:
    explicit PeerCar(PeerCarSettings settings = {}) : settings_(settings) {}

    /// Takes a sample. Returns false (and ignores it) when its sequence number is not newer than the
    /// newest taken, or a number in it is not finite.
    bool receive(const PeerCarSample& sample);
    /// The pose to show at local time `localTimeS` (the receive clock).
    PeerPose poseAt(double localTimeS) const;
    /// The newest sample taken, if any.
    std::optional<PeerCarSample> latest() const;
    /// Local time minus sender time, s (the smallest seen; 0 before any sample).
    double clockOffsetS() const { return offsetS_.value_or(0.0); }
    std::size_t samplesKept() const { return samples_.size(); }
    std::uint64_t samplesIgnored() const { return ignored_; }
    /// Forgets everything (the peer restarted).
    void reset();
    const PeerCarSettings& settings() const { return settings_; }

private:
    PeerCarSettings settings_;
    std::deque<PeerCarSample> samples_;  ///< by sequence, oldest first
    std::optional<double> offsetS_;
    std::uint64_t ignored_ = 0;
};

// ---- the maths, as free functions (unit-tested) ---------------------------------------------

/// Unit forward vector in the world XZ plane for a heading (CarState.h): (sin yaw, 0, cos yaw).
glm::vec3 headingVector(float yawRad);
/// Shortest-way angle blend: a + t * wrap(b - a), radians; t in [0, 1].
float lerpAngle(float a, float b, float t);
/// The pose between `a` and `b` at sender time `senderTimeS` (clamped into [a.sent, b.sent]).
PeerPose interpolatePeer(const PeerCarSample& a, const PeerCarSample& b, double senderTimeS);
/// The pose `senderTimeS - last.sentTimeS` past `last`, moved along its heading at its speed for at
/// most `maxExtrapolationS`; Extrapolated within it, Stale beyond (held at the limit).
PeerPose extrapolatePeer(const PeerCarSample& last, double senderTimeS, double maxExtrapolationS);

/// Distance driven along the circuit, m: (lap - 1) * lapLength + s, so the grid (lap 0, s just
/// before the line) is slightly negative and the line crossing is continuous.
double lapProgressM(int lap, double s, double lapLengthM);
/// Time gap between the cars, s, + = the peer is ahead: the distance between them along the
/// circuit over the trailing car's speed (at least 1 m/s, so a car at rest gives a large but finite gap).
double gapSeconds(double peerProgressM, double ownProgressM, float ownSpeedMps, float peerSpeedMps);

/// The HUD's peer line: "peer: no data", "peer: lap 2, +1.3 s" (ahead), "peer: lap 1, -0.4 s",
/// with ", stale" or ", late" added when the samples stopped.
std::string peerHudLine(const PeerPose& pose, std::optional<double> gapS);

}  // namespace hd
