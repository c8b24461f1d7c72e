// PeerLink (--peer): two instances on loopback see each other's car, interpolated 100 ms in the
// past, with the lap in the HUD line; bad addresses are one line. The packets are real UDP; the
// test waits (with a generous timeout) for each to arrive, and every verdict is on local sim time.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "app/PeerLink.h"
#include "common/WaitFor.h"

namespace hd {
namespace {

constexpr int kPortA = 39441;
constexpr int kPortB = 39442;

CarState carAt(double t, float speedMps) {
    CarState c;
    c.timeS = t;
    c.position = {speedMps * static_cast<float>(t), 0.5f, 3.0f};
    c.yawRad = std::numbers::pi_v<float> / 2.0f;  // faces +X
    c.speedMps = speedMps;
    return c;
}

/// Waits until `link` has received a car sent at `timeS` (or gives up after 2 s of wall time).
bool arrived(const PeerLink& link, double timeS) {
    return test::waitFor(
        [&] {
            const auto got = link.receiver().latestCar();
            return got && std::abs(got->value.timeS - timeS) < 1e-6;
        },
        std::chrono::seconds(2));
}

TEST(PeerLink, TwoInstancesSeeEachOthersCarInterpolated) {
    auto a = PeerLink::open("127.0.0.1:" + std::to_string(kPortB), kPortA, "");
    ASSERT_TRUE(a) << a.error();
    auto b = PeerLink::open("127.0.0.1:" + std::to_string(kPortA), kPortB, "");
    ASSERT_TRUE(b) << b.error();
    EXPECT_NE((*a)->describe().find("127.0.0.1:" + std::to_string(kPortA)), std::string::npos) << (*a)->describe();

    EXPECT_EQ((*b)->display(nullptr, 0, 0.0, 0.0f, 0.0).pose.status, PeerStatus::NoData);
    PeerDisplay atB, atA;
    for (int i = 0; i <= 60; ++i) {
        const double t = i / 30.0;
        (*a)->sendOwn(carAt(t, 10.0f), 1, t);
        ASSERT_TRUE(arrived(**b, t)) << "A's car of t=" << t << " did not reach B";
        atB = (*b)->display(nullptr, 1, 0.0, 0.0f, t);
        (*b)->sendOwn(carAt(t, -4.0f), 2, t);
        ASSERT_TRUE(arrived(**a, t)) << "B's car of t=" << t << " did not reach A";
        atA = (*a)->display(nullptr, 1, 0.0, 0.0f, t);
    }
    // Shown 100 ms in the past (PeerCarSettings::interpolationDelayS), between two samples.
    ASSERT_TRUE(atB.visible);
    EXPECT_EQ(atB.pose.status, PeerStatus::Interpolated);
    EXPECT_NEAR(atB.car.position.x, 10.0f * 1.9f, 0.05f);
    EXPECT_NEAR(atB.car.position.z, 3.0f, 1e-4f);
    EXPECT_NEAR(atB.pose.yawRad, std::numbers::pi_v<float> / 2.0f, 1e-4f);
    EXPECT_NE(atB.hudLine.find("lap 1"), std::string::npos) << atB.hudLine;
    ASSERT_TRUE(atA.visible);
    EXPECT_NEAR(atA.car.position.x, -4.0f * 1.9f, 0.05f);
    EXPECT_EQ(atA.pose.lap, 2);

    // Silence: extrapolated briefly along the last velocity, then stale and held.
    const PeerDisplay late = (*b)->display(nullptr, 1, 0.0, 0.0f, 2.0 + 0.2);
    EXPECT_EQ(late.pose.status, PeerStatus::Extrapolated);
    EXPECT_GT(late.car.position.x, 20.0f);
    const PeerDisplay stale = (*b)->display(nullptr, 1, 0.0, 0.0f, 2.0 + 2.0);
    EXPECT_EQ(stale.pose.status, PeerStatus::Stale);
    EXPECT_NE(stale.hudLine.find("stale"), std::string::npos) << stale.hudLine;
}

TEST(PeerLink, OneSendPerThirtiethOfASecond) {
    auto a = PeerLink::open("127.0.0.1:" + std::to_string(kPortB), kPortA, "");
    ASSERT_TRUE(a) << a.error();
    auto b = PeerLink::open("127.0.0.1:" + std::to_string(kPortA), kPortB, "");
    ASSERT_TRUE(b) << b.error();
    // Called every 240 Hz tick for one second: 30 packets, not 240.
    for (int tick = 0; tick < 240; ++tick) (*a)->sendOwn(carAt(tick / 240.0, 5.0f), 1, tick / 240.0);
    const double lastSent = 29.0 / 30.0;
    ASSERT_TRUE(arrived(**b, std::round(lastSent * 240.0) / 240.0));
    // A datagram a frame (the bundle, with no shape events); let any stragglers land first.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ((*b)->receiver().counters().received, 30u) << (*b)->receiver().counters().text();
    EXPECT_EQ((*b)->receiver().counters().ignored(), 0u);
}

TEST(PeerLink, BadAddressesAreOneLine) {
    const auto bad = PeerLink::open("nohost", 0, "");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().find("--peer"), std::string::npos) << bad.error();
    EXPECT_EQ(bad.error().find('\n'), std::string::npos);

    const auto unresolved = PeerLink::open("nosuch.invalid:9000", kPortA, "");
    ASSERT_FALSE(unresolved);
    EXPECT_NE(unresolved.error().find("nosuch.invalid"), std::string::npos) << unresolved.error();

    auto first = PeerLink::open("127.0.0.1:" + std::to_string(kPortB), kPortA, "");
    ASSERT_TRUE(first) << first.error();
    const auto inUse = PeerLink::open("127.0.0.1:" + std::to_string(kPortB), kPortA, "");
    ASSERT_FALSE(inUse);
    EXPECT_NE(inUse.error().find("--peer-port " + std::to_string(kPortA)), std::string::npos) << inUse.error();
    EXPECT_EQ(inUse.error().find('\n'), std::string::npos);
}

}  // namespace
}  // namespace hd
