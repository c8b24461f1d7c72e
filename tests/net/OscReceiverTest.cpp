// The receiver on loopback: every fault is counted and never applied; duplicated, out-of-order
// and lost bundles; a flood keeps the newest and never stalls a reader; a port in use and a host
// that does not resolve are one line; the silence failsafe on the receiver's own receive times.
// Verdicts never depend on wall-clock timing beyond generous waits for packets to arrive.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <lo/lo.h>

#include "net/HostPort.h"
#include "net/OscEncode.h"
#include "net/OscReceiver.h"
#include "net/OscSender.h"
#include "net/RemoteControls.h"

#include "common/WaitFor.h"

namespace hd {
namespace {

using namespace std::chrono_literals;

using test::waitFor;

struct Loopback {
    std::unique_ptr<OscReceiver> receiver;
    std::unique_ptr<OscSender> sender;
    explicit Loopback(OscReceiverSettings s = {}) {
        s.port = 0;
        auto r = OscReceiver::open(s);
        EXPECT_TRUE(r) << (r ? "" : r.error());
        if (!r) return;
        receiver = std::move(*r);
        auto t = OscSender::open(HostPort{"127.0.0.1", receiver->port()});
        EXPECT_TRUE(t) << (t ? "" : t.error());
        if (t) sender = std::move(*t);
    }
    /// Waits until `n` datagrams were read.
    bool received(std::uint64_t n) const {
        return waitFor([&] { return receiver->counters().received >= n; }) && waitFor([&] {
                   const OscCounters c = receiver->counters();
                   return c.accepted + c.ignored() + c.rateLimited >= n;
               });
    }
};

OscFrame frameWith(float steer, PedalZone zone = PedalZone::Forward) {
    OscFrame f;
    f.imageWidth = 320;
    f.imageHeight = 240;
    for (PartId p : kAllParts) f.motion[p].part = p;
    Controls c;
    c.steer = steer;
    c.zone = zone;
    f.controls = c;
    f.car = OscCarState{1.0, 2.0f, 0.0f, 3.0f, 0.5f, 10.0f, 1};
    return f;
}

std::vector<std::uint8_t> bundleBytes(std::uint32_t seq, float steer) {
    OscFrame f = frameWith(steer);
    f.sequence = seq;
    return serialise(encodeFrameBundle(f).get());
}

template <typename... A>
std::vector<std::uint8_t> message(const char* path, const char* types, A... args) {
    LoMessage m(lo_message_new());
    lo_message_add(m.get(), types, args...);
    return serialise(m.get(), path);
}

TEST(OscReceiver, SaysWhereItListensOnLoopback) {
    Loopback l;
    ASSERT_TRUE(l.receiver);
    EXPECT_NE(l.receiver->listening().find("127.0.0.1:" + std::to_string(l.receiver->port())), std::string::npos);
    EXPECT_NE(l.receiver->listening().find("loopback"), std::string::npos);
}

TEST(OscReceiver, KeepsTheSendersFrameControlsAndCar) {
    Loopback l;
    ASSERT_TRUE(l.sender);
    OscFrame f = frameWith(0.4f);
    f.motion.timeS = 2.5;
    l.sender->sendFrame(f, {OscShapeEvent{PartId::RightHand, true, 0}});
    ASSERT_TRUE(l.received(2));
    const auto c = l.receiver->latestControls();
    ASSERT_TRUE(c);
    EXPECT_FLOAT_EQ(c->value.steer, 0.4f);
    EXPECT_EQ(c->sequence, 0u);
    EXPECT_DOUBLE_EQ(c->timeTagS, 2.5);
    const auto car = l.receiver->latestCar();
    ASSERT_TRUE(car);
    EXPECT_EQ(car->value, *f.car);
    EXPECT_EQ(car->sequence, 0u);
    ASSERT_TRUE(l.receiver->latestMotion());
    EXPECT_EQ(l.receiver->latestMotion()->value.imageWidth, 320);
    const auto shapes = l.receiver->takeShapeEvents();
    ASSERT_EQ(shapes.size(), 1u);
    EXPECT_TRUE(shapes[0].press);
    EXPECT_EQ(l.receiver->counters().accepted, 2u);
}

TEST(OscReceiver, CountsAndIgnoresEveryFaultWithoutApplyingIt) {
    Loopback l;
    ASSERT_TRUE(l.sender);
    l.sender->sendControls(Controls{0.2f, 0.0f, 0.0f, false, PedalZone::Forward, 0});
    ASSERT_TRUE(l.received(1));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<std::vector<std::uint8_t>> bad = {
        {'j', 'u', 'n', 'k'},                                                       // malformed
        message("/handdrive/controls", "ffff", 0.9f, 1.0f, 0.0f, 0.0f),             // wrong type tags
        message("/handdrive/wheel", "f", 0.9f),                                     // unknown address
        message("/handdrive/controls", "fsff", nan, "forward", 0.0f, 0.0f),         // NaN
        message("/handdrive/controls", "fsff", 0.9f, "forward", 7.0f, 0.0f),        // out of range
        message("/handdrive/controls", "fsff", static_cast<float>(INFINITY), "brake", 0.0f, 0.0f),  // infinite
    };
    for (const auto& b : bad) l.sender->sendRaw(b.data(), b.size());
    ASSERT_TRUE(l.received(1 + bad.size()));
    const OscCounters c = l.receiver->counters();
    EXPECT_EQ(c.malformed, 1u);
    EXPECT_EQ(c.wrongTypes, 1u);
    EXPECT_EQ(c.unknownAddress, 1u);
    EXPECT_EQ(c.outOfRange, 3u);
    EXPECT_EQ(c.ignored(), 6u);
    EXPECT_EQ(c.accepted, 1u);
    EXPECT_FLOAT_EQ(l.receiver->latestControls()->value.steer, 0.2f);  // none of them was applied
    EXPECT_NE(c.text().find("6 ignored"), std::string::npos);
}

TEST(OscReceiver, DropsDuplicatedAndOutOfOrderBundlesAndCountsLoss) {
    Loopback l;
    ASSERT_TRUE(l.sender);
    // 0, 1, 1 (duplicate), 0 (late), 4 (2 and 3 lost), 3 (late).
    const std::vector<std::pair<std::uint32_t, float>> order = {{0, 0.0f}, {1, 0.1f}, {1, 0.9f}, {0, 0.9f}, {4, 0.4f}, {3, 0.9f}};
    for (std::size_t i = 0; i < order.size(); ++i) {
        const auto b = bundleBytes(order[i].first, order[i].second);
        l.sender->sendRaw(b.data(), b.size());
        // One at a time, so that the verdicts do not depend on how the receiver batches.
        ASSERT_TRUE(l.received(i + 1));
    }
    ASSERT_TRUE(l.received(order.size()));
    const OscCounters c = l.receiver->counters();
    EXPECT_EQ(c.accepted, 3u);
    EXPECT_EQ(c.duplicate, 1u);
    EXPECT_EQ(c.outOfOrder, 2u);
    EXPECT_EQ(c.missed, 2u);
    const auto controls = l.receiver->latestControls();
    ASSERT_TRUE(controls);
    EXPECT_EQ(controls->sequence, 4u);
    EXPECT_FLOAT_EQ(controls->value.steer, 0.4f);
}

TEST(OscReceiver, AFloodKeepsTheNewestAndNeverStallsAReader) {
    OscReceiverSettings s;
    s.maxPacketsPerS = 2000.0;  // well below what the flood sends
    Loopback l(s);
    ASSERT_TRUE(l.sender);
    std::atomic<bool> flooding{true};
    double worstReadMs = 0.0;
    std::uint64_t reads = 0;
    // The "simulation": reads the newest controls in a tight loop while the flood runs.
    std::thread sim([&] {
        while (flooding) {
            const auto t0 = std::chrono::steady_clock::now();
            (void)l.receiver->latestControls();
            worstReadMs = std::max(worstReadMs, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            ++reads;
        }
    });
    constexpr int kFlood = 50000;
    for (int i = 0; i < kFlood; ++i) l.sender->sendFrame(frameWith(i == kFlood - 1 ? -0.75f : 0.25f));
    // The last one is the newest; it must be what is kept once the flood has drained.
    const bool newest = waitFor([&] {
        const auto c = l.receiver->latestControls();
        return c && c->sequence == static_cast<std::uint32_t>(kFlood - 1);
    });
    flooding = false;
    sim.join();
    EXPECT_TRUE(newest) << l.receiver->counters().text();
    EXPECT_FLOAT_EQ(l.receiver->latestControls()->value.steer, -0.75f);
    const OscCounters c = l.receiver->counters();
    EXPECT_GT(c.rateLimited, 0u) << c.text();
    EXPECT_LT(c.accepted, static_cast<std::uint64_t>(kFlood));
    EXPECT_EQ(c.ignored(), 0u);
    EXPECT_GT(reads, 1000u);
    // Generous: a reader only ever waits for the receiver's short copy under its lock.
    EXPECT_LT(worstReadMs, 100.0);
}

TEST(OscReceiver, APortInUseIsOneLineNamingIt) {
    Loopback l;
    ASSERT_TRUE(l.receiver);
    OscReceiverSettings s;
    s.port = l.receiver->port();
    auto second = OscReceiver::open(s);
    ASSERT_FALSE(second);
    EXPECT_NE(second.error().find(std::to_string(s.port)), std::string::npos) << second.error();
    EXPECT_NE(second.error().find("already in use"), std::string::npos) << second.error();
    EXPECT_EQ(second.error().find('\n'), std::string::npos);
}

TEST(OscReceiver, AHostThatDoesNotResolveIsOneLineNamingIt) {
    auto s = OscSender::open(HostPort{"nosuch.invalid", 9000});
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("nosuch.invalid"), std::string::npos) << s.error();
    EXPECT_EQ(s.error().find('\n'), std::string::npos);
    OscReceiverSettings rs;
    rs.port = 0;
    rs.bindAddress = "nosuch.invalid";
    auto r = OscReceiver::open(rs);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("nosuch.invalid"), std::string::npos) << r.error();
}

TEST(OscReceiver, SilenceTriggersTheFailsafeAndPacketsResumeControl) {
    Loopback l;
    ASSERT_TRUE(l.sender);
    RemoteControls remote;
    // The failsafe runs on a made-up clock: seconds after the receiver's receive time.
    const auto seconds = [](NetClock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); };
    l.sender->sendFrame(frameWith(0.5f));
    ASSERT_TRUE(l.received(1));
    auto c = l.receiver->latestControls();
    ASSERT_TRUE(c);
    remote.received(c->value, seconds(c->receivedAt));
    const double t0 = seconds(c->receivedAt);
    EXPECT_FLOAT_EQ(remote.at(t0 + 0.1).steer, 0.5f);
    EXPECT_EQ(remote.at(t0 + 0.4).zone, PedalZone::Neutral);
    EXPECT_EQ(remote.at(t0 + 0.8).zone, PedalZone::Brake);
    EXPECT_NE(remote.status().find("braking"), std::string::npos);
    l.sender->sendFrame(frameWith(-0.3f));
    ASSERT_TRUE(l.received(2));
    c = l.receiver->latestControls();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->serial, 2u);
    remote.received(c->value, seconds(c->receivedAt));
    EXPECT_FLOAT_EQ(remote.at(seconds(c->receivedAt)).steer, -0.3f);
    EXPECT_EQ(remote.link(), RemoteControls::Link::Live);
}

}  // namespace
}  // namespace hd
