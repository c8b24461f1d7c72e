#include "sim/PeerCar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace hd {

namespace {

bool finite(const PeerCarSample& s) {
    return std::isfinite(s.sentTimeS) && std::isfinite(s.receivedTimeS) && std::isfinite(s.position.x) && std::isfinite(s.position.y) &&
           std::isfinite(s.position.z) && std::isfinite(s.yawRad) && std::isfinite(s.speedMps);
}

PeerPose poseOf(const PeerCarSample& s, PeerStatus status) {
    PeerPose p;
    p.status = status;
    p.position = s.position;
    p.yawRad = s.yawRad;
    p.speedMps = s.speedMps;
    p.lap = s.lap;
    p.senderTimeS = s.sentTimeS;
    return p;
}

}  // namespace

std::string_view toString(PeerStatus status) {
    switch (status) {
        case PeerStatus::NoData: return "no data";
        case PeerStatus::Interpolated: return "interpolated";
        case PeerStatus::Extrapolated: return "extrapolated";
        case PeerStatus::Stale: return "stale";
    }
    return "no data";
}

bool PeerCar::receive(const PeerCarSample& sample) {
    if (!finite(sample) || (!samples_.empty() && sample.sequence <= samples_.back().sequence)) {
        ++ignored_;
        return false;
    }
    samples_.push_back(sample);
    while (samples_.size() > std::max<std::size_t>(2, settings_.historySamples)) samples_.pop_front();
    const double offset = sample.receivedTimeS - sample.sentTimeS;
    offsetS_ = offsetS_ ? std::min(*offsetS_, offset) : offset;
    return true;
}

PeerPose PeerCar::poseAt(double localTimeS) const {
    if (samples_.empty()) return {};
    const double target = localTimeS - settings_.interpolationDelayS - clockOffsetS();
    const PeerCarSample& last = samples_.back();
    if (target >= last.sentTimeS) return extrapolatePeer(last, target, settings_.maxExtrapolationS);
    if (target <= samples_.front().sentTimeS) return poseOf(samples_.front(), PeerStatus::Interpolated);
    // Sequence order is send order, so sent times rise along the deque (a sender whose clock
    // stepped back gives a held pose here, never a jump backwards in the list).
    const auto after = std::upper_bound(samples_.begin(), samples_.end(), target,
                                        [](double t, const PeerCarSample& s) { return t < s.sentTimeS; });
    return interpolatePeer(*(after - 1), *after, target);
}

std::optional<PeerCarSample> PeerCar::latest() const {
    if (samples_.empty()) return std::nullopt;
    return samples_.back();
}

void PeerCar::reset() {
    samples_.clear();
    offsetS_.reset();
}

glm::vec3 headingVector(float yawRad) { return {std::sin(yawRad), 0.0f, std::cos(yawRad)}; }

float lerpAngle(float a, float b, float t) {
    constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
    float d = std::fmod(b - a, kTwoPi);
    if (d > std::numbers::pi_v<float>) d -= kTwoPi;
    if (d < -std::numbers::pi_v<float>) d += kTwoPi;
    return a + t * d;
}

PeerPose interpolatePeer(const PeerCarSample& a, const PeerCarSample& b, double senderTimeS) {
    const double span = b.sentTimeS - a.sentTimeS;
    const float t = span > 0.0 ? static_cast<float>(std::clamp((senderTimeS - a.sentTimeS) / span, 0.0, 1.0)) : 1.0f;
    PeerPose p;
    p.status = PeerStatus::Interpolated;
    p.position = a.position + (b.position - a.position) * t;
    p.yawRad = lerpAngle(a.yawRad, b.yawRad, t);
    p.speedMps = a.speedMps + (b.speedMps - a.speedMps) * t;
    // The lap changes at the line, which lies between the two samples: take the one nearer.
    p.lap = t < 0.5f ? a.lap : b.lap;
    p.senderTimeS = a.sentTimeS + span * static_cast<double>(t);
    return p;
}

PeerPose extrapolatePeer(const PeerCarSample& last, double senderTimeS, double maxExtrapolationS) {
    const double late = std::max(0.0, senderTimeS - last.sentTimeS);
    const double ahead = std::min(late, std::max(0.0, maxExtrapolationS));
    PeerPose p = poseOf(last, late > maxExtrapolationS ? PeerStatus::Stale : late > 0.0 ? PeerStatus::Extrapolated : PeerStatus::Interpolated);
    p.position = last.position + headingVector(last.yawRad) * (last.speedMps * static_cast<float>(ahead));
    p.senderTimeS = last.sentTimeS + ahead;
    p.lateS = late;
    return p;
}

double lapProgressM(int lap, double s, double lapLengthM) { return static_cast<double>(lap - 1) * lapLengthM + s; }

double gapSeconds(double peerProgressM, double ownProgressM, float ownSpeedMps, float peerSpeedMps) {
    const double d = peerProgressM - ownProgressM;
    // The trailing car has to cover the distance: its speed turns metres into seconds.
    const double trailing = d >= 0.0 ? std::abs(static_cast<double>(ownSpeedMps)) : std::abs(static_cast<double>(peerSpeedMps));
    return d / std::max(trailing, 1.0);
}

std::string peerHudLine(const PeerPose& pose, std::optional<double> gapS) {
    if (pose.status == PeerStatus::NoData) return "peer: no data";
    char buf[96];
    int n = std::snprintf(buf, sizeof buf, "peer: lap %d", std::max(pose.lap, 0));
    if (gapS && std::isfinite(*gapS)) n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ", %+.1f s", *gapS);
    if (pose.status == PeerStatus::Stale)
        std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ", stale (%.1f s)", pose.lateS);
    else if (pose.status == PeerStatus::Extrapolated)
        std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ", late");
    return buf;
}

}  // namespace hd
