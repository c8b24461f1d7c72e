// NetworkControls (app/NetworkDrive.h) on loopback: a sender's controls apply as they are and win
// over its motion; a motion-only stream (`handdrive track --osc`) goes through the local gestures,
// whose own failsafe then acts on the motion (hands lost -> Neutral, then Brake 0.5 s of frame
// time later) while the network is live; silence hands over to the network failsafe.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/NetworkDrive.h"

#include "common/WaitFor.h"

namespace hd {
namespace {

using namespace std::chrono_literals;

using test::waitFor;

struct Rig {
    std::unique_ptr<OscReceiver> receiver;
    std::unique_ptr<OscSender> sender;
    Rig() {
        OscReceiverSettings s;
        s.port = 0;
        receiver = std::move(*OscReceiver::open(s));
        sender = std::move(*OscSender::open(HostPort{"127.0.0.1", receiver->port()}));
    }
    void send(const OscFrame& f) {
        const auto before = receiver->counters().accepted;
        sender->sendFrame(f);
        ASSERT_TRUE(waitFor([&] { return receiver->counters().accepted > before; }));
    }
};

OscFrame motionOnly(double timeS) {
    OscFrame f;
    f.imageWidth = 320;
    f.imageHeight = 240;
    f.motion.timeS = timeS;
    for (PartId p : kAllParts) f.motion[p].part = p;  // every part Lost
    return f;
}

TEST(NetworkControls, ControlsApplyAsSentAndWinOverMotion) {
    Rig rig;
    NetworkControls net(*rig.receiver, GestureSettings{});
    OscFrame f = motionOnly(0.0);
    Controls c;
    c.steer = 0.6f;
    c.zone = PedalZone::Forward;
    f.controls = c;
    rig.send(f);
    const Controls applied = net.controlsFor(NetClock::now(), 0.0f);
    EXPECT_EQ(applied, c);
    EXPECT_EQ(net.link(), RemoteControls::Link::Live);
}

TEST(NetworkControls, AMotionOnlyStreamDrivesThroughTheLocalGestures) {
    Rig rig;
    NetworkControls net(*rig.receiver, GestureSettings{});
    // 30 fps of frames in which no hand is seen: the gestures' failsafe, in frame time.
    Controls last;
    for (int k = 0; k <= 24; ++k) {
        rig.send(motionOnly(k / 30.0));
        last = net.controlsFor(NetClock::now(), 0.0f);
        EXPECT_EQ(net.link(), RemoteControls::Link::Live);
    }
    EXPECT_EQ(last.zone, PedalZone::Brake) << "0.8 s of frames without a left hand must brake";
    EXPECT_FALSE(net.message().empty());
    // Then silence: the network failsafe, on the caller's clock.
    net.controlsFor(NetClock::now() + 2s, 0.0f);
    EXPECT_EQ(net.link(), RemoteControls::Link::Braking);
    EXPECT_NE(net.message().find("network: no packets"), std::string::npos);
}

}  // namespace
}  // namespace hd
