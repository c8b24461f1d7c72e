// PeerCar: the peer's car from its samples: interpolation a fixed delay back, extrapolation when
// late and then stale, older sequence numbers ignored, clock offsets, and the gap maths.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/PeerCar.h"

namespace hd {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

/// A peer driving along +Z at 20 m/s, one sample every 1/30 s, arriving `latencyS` later on a
/// local clock `offsetS` ahead of the sender's.
PeerCarSample along(std::uint32_t seq, double latencyS = 0.0, double offsetS = 0.0) {
    PeerCarSample s;
    s.sequence = seq;
    s.sentTimeS = seq / 30.0;
    s.receivedTimeS = s.sentTimeS + latencyS + offsetS;
    s.position = {1.0f, 0.5f, 20.0f * static_cast<float>(s.sentTimeS)};
    s.yawRad = 0.0f;
    s.speedMps = 20.0f;
    s.lap = 1;
    return s;
}

TEST(PeerCar, NoSamplesIsNoData) {
    const PeerCar peer;
    EXPECT_EQ(peer.poseAt(1.0).status, PeerStatus::NoData);
    EXPECT_EQ(peerHudLine(peer.poseAt(1.0), std::nullopt), "peer: no data");
}

TEST(PeerCar, InterpolatesAFixedDelayBack) {
    PeerCar peer;  // 100 ms delay
    for (std::uint32_t i = 0; i <= 30; ++i) ASSERT_TRUE(peer.receive(along(i)));
    // At local 0.6 s the peer is shown at its 0.5 s, between samples 15 and 16: z = 10 m.
    const PeerPose p = peer.poseAt(0.6);
    EXPECT_EQ(p.status, PeerStatus::Interpolated);
    EXPECT_NEAR(p.position.z, 10.0f, 1e-4f);
    EXPECT_NEAR(p.position.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.senderTimeS, 0.5, 1e-9);
    EXPECT_EQ(p.lap, 1);
    // Before the first sample: held at it.
    EXPECT_NEAR(peer.poseAt(-5.0).position.z, 0.0f, 1e-6f);
}

TEST(PeerCar, ExtrapolatesWhenLateThenHoldsAndIsStale) {
    PeerCar peer;
    for (std::uint32_t i = 0; i <= 30; ++i) peer.receive(along(i));  // the last one sent at 1.0 s, z = 20 m
    const PeerPose late = peer.poseAt(1.1 + 0.2);                    // 0.2 s past the last sample
    EXPECT_EQ(late.status, PeerStatus::Extrapolated);
    EXPECT_NEAR(late.position.z, 24.0f, 1e-4f);
    EXPECT_NEAR(late.lateS, 0.2, 1e-9);
    const PeerPose stale = peer.poseAt(1.1 + 2.0);
    EXPECT_EQ(stale.status, PeerStatus::Stale);
    EXPECT_NEAR(stale.position.z, 25.0f, 1e-4f);  // held 250 ms ahead
    EXPECT_EQ(peerHudLine(stale, 0.5), "peer: lap 1, +0.5 s, stale (2.0 s)");
    EXPECT_EQ(peerHudLine(late, -1.25), "peer: lap 1, -1.2 s, late");
}

TEST(PeerCar, ExtrapolationFollowsTheHeading) {
    PeerCarSample s;
    s.yawRad = kPi / 2.0f;  // facing +X
    s.speedMps = 10.0f;
    const PeerPose p = extrapolatePeer(s, 0.1, 0.25);
    EXPECT_NEAR(p.position.x, 1.0f, 1e-5f);
    EXPECT_NEAR(p.position.z, 0.0f, 1e-5f);
    s.speedMps = -10.0f;  // reversing
    EXPECT_NEAR(extrapolatePeer(s, 0.1, 0.25).position.x, -1.0f, 1e-5f);
}

TEST(PeerCar, OlderAndRepeatedSequencesAndNaNAreIgnored) {
    PeerCar peer;
    EXPECT_TRUE(peer.receive(along(5)));
    EXPECT_FALSE(peer.receive(along(5)));
    EXPECT_FALSE(peer.receive(along(3)));  // reordered on the way: too old now
    PeerCarSample bad = along(6);
    bad.position.x = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(peer.receive(bad));
    bad = along(7);
    bad.sentTimeS = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(peer.receive(bad));
    EXPECT_TRUE(peer.receive(along(8)));
    EXPECT_EQ(peer.samplesKept(), 2u);
    EXPECT_EQ(peer.samplesIgnored(), 4u);
    EXPECT_EQ(peer.latest()->sequence, 8u);
}

TEST(PeerCar, ClockOffsetIsTheLeastDelayedPacketsAndJitterDoesNotShow) {
    // Local clock 100 s ahead, network latency 20..60 ms: the pose still runs smoothly on the
    // sender's time base, 100 ms + the 20 ms floor behind.
    PeerCar peer;
    for (std::uint32_t i = 0; i <= 60; ++i) peer.receive(along(i, 0.02 + 0.04 * ((i * 7) % 5) / 4.0, 100.0));
    EXPECT_NEAR(peer.clockOffsetS(), 100.02, 1e-9);
    const PeerPose p = peer.poseAt(100.0 + 1.0 + 0.12);
    EXPECT_EQ(p.status, PeerStatus::Interpolated);
    EXPECT_NEAR(p.senderTimeS, 1.0, 1e-9);
    EXPECT_NEAR(p.position.z, 20.0f, 1e-3f);
}

TEST(PeerCar, HistoryIsBounded) {
    PeerCarSettings s;
    s.historySamples = 8;
    PeerCar peer(s);
    for (std::uint32_t i = 0; i < 100; ++i) peer.receive(along(i));
    EXPECT_EQ(peer.samplesKept(), 8u);
}

TEST(PeerCarMaths, AngleBlendTakesTheShortWay) {
    EXPECT_NEAR(lerpAngle(0.0f, 1.0f, 0.5f), 0.5f, 1e-6f);
    // From +170 to -170 degrees the short way goes through 180, not through 0.
    const float a = 170.0f * kPi / 180.0f, b = -170.0f * kPi / 180.0f;
    const float mid = lerpAngle(a, b, 0.5f);
    EXPECT_NEAR(std::cos(mid), -1.0f, 1e-5f);
    EXPECT_NEAR(lerpAngle(a, b, 0.0f), a, 1e-6f);
}

TEST(PeerCarMaths, InterpolationTakesTheNearerLapAtTheLine) {
    PeerCarSample a = along(0), b = along(1);
    a.lap = 1;
    b.lap = 2;
    EXPECT_EQ(interpolatePeer(a, b, 0.01).lap, 1);
    EXPECT_EQ(interpolatePeer(a, b, 0.03).lap, 2);
}

TEST(PeerCarMaths, LapProgressIsContinuousAcrossTheLine) {
    const double L = 1000.0;
    EXPECT_DOUBLE_EQ(lapProgressM(0, 992.0, L), -8.0);  // on the grid, 8 m before the line
    EXPECT_DOUBLE_EQ(lapProgressM(1, 0.0, L), 0.0);
    EXPECT_DOUBLE_EQ(lapProgressM(2, 10.0, L), 1010.0);
}

TEST(PeerCarMaths, GapIsDistanceOverTheTrailingCarsSpeed) {
    EXPECT_DOUBLE_EQ(gapSeconds(120.0, 100.0, 20.0f, 40.0f), 1.0);    // peer 20 m ahead, I do 20 m/s
    EXPECT_DOUBLE_EQ(gapSeconds(100.0, 120.0, 40.0f, 10.0f), -2.0);   // peer 20 m behind at 10 m/s
    EXPECT_DOUBLE_EQ(gapSeconds(110.0, 100.0, 0.0f, 0.0f), 10.0);     // at rest: 1 m/s floor
    EXPECT_DOUBLE_EQ(gapSeconds(100.0, 100.0, 30.0f, 30.0f), 0.0);
}

}  // namespace
}  // namespace hd
