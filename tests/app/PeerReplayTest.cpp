// PeerReplay (another drive's telemetry as the peer's stream) and peerDisplay (the peer's pose, lap
// and gap against this simulation), without a window or a network.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/PeerReplay.h"
#include "sim/Telemetry.h"

#ifndef HANDDRIVE_SOURCE_DIR
#define HANDDRIVE_SOURCE_DIR "."
#endif

namespace hd {
namespace {

std::string telemetry(int rows, double dt) {
    std::string t = std::string(kTelemetryHeader) + "\n";
    for (int i = 0; i < rows; ++i) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%.4f,1.0000,0.5000,%.4f,0.000,72.000,0.0000,1.0000,0.0000,none,2,1,%.4f,1\n", i * dt, 20.0 * i * dt,
                      i * dt);
        t += buf;
    }
    return t;
}

TEST(PeerReplay, SamplesAtThePacketRate) {
    auto r = PeerReplay::fromText(telemetry(241, 1.0 / 240.0), "t.csv", 1.0 / 30.0);
    ASSERT_TRUE(r.has_value()) << r.error();
    // One second of 240 Hz rows at 30 packets a second: 31 samples, 0 .. 1 s.
    ASSERT_EQ(r->samples().size(), 31u);
    EXPECT_EQ(r->samples()[0].sequence, 0u);
    EXPECT_EQ(r->samples()[30].sequence, 30u);
    EXPECT_NEAR(r->samples()[30].sentTimeS, 1.0, 1e-3);
    EXPECT_NEAR(r->samples()[30].speedMps, 20.0f, 1e-4f);
    EXPECT_NEAR(r->samples()[30].position.z, 20.0f, 0.01f);
    EXPECT_EQ(r->samples()[30].lap, 1);
}

TEST(PeerReplay, BadFilesAreOneLineNamingTheLine) {
    EXPECT_EQ(PeerReplay::fromText("", "t.csv").error(), "t.csv: empty file, expected the telemetry header");
    EXPECT_EQ(PeerReplay::fromText("a,b\n", "t.csv").error().substr(0, 40), "t.csv: line 1: expected the telemetry he");
    std::string t = telemetry(3, 0.1);
    t.replace(t.find("1.0000,0.5000"), 6, "nan000");
    EXPECT_EQ(PeerReplay::fromText(t, "t.csv").error(), "t.csv: line 2: field 'x': expected a finite number");
    EXPECT_EQ(PeerReplay::fromText(std::string(kTelemetryHeader) + "\n1,2,3\n", "t.csv").error(),
              "t.csv: line 2: expected 14 comma-separated fields, got 3");
}

TEST(PeerReplay, AGhostOfTheSameDriveIsTheInterpolationDelayBehind) {
    auto track = Track::load(trackPath(HANDDRIVE_SOURCE_DIR, "default"));
    ASSERT_TRUE(track.has_value()) << track.error();
    Simulation own(std::make_shared<const Track>(std::move(*track)));
    std::string text = std::string(kTelemetryHeader) + "\n";
    Controls go;
    go.throttle = 0.6f;
    while (own.time() < 6.0) {
        own.step(go);
        text += telemetryRow(own) + "\n";
    }
    auto replay = PeerReplay::fromText(text, "own.csv");
    ASSERT_TRUE(replay.has_value()) << replay.error();
    PeerGhost ghost(std::make_shared<const PeerReplay>(std::move(*replay)));
    const PeerDisplay d = ghost.at(own, own.time());
    EXPECT_TRUE(d.visible);
    EXPECT_EQ(d.pose.status, PeerStatus::Interpolated);
    ASSERT_TRUE(d.gapS.has_value());
    // The ghost is shown 100 ms back, so it trails by about 0.1 s.
    EXPECT_NEAR(*d.gapS, -0.1, 0.02);
    EXPECT_EQ(d.hudLine, "peer: lap 1, -0.1 s");
    // Without a circuit there is no gap, but still a pose.
    Simulation flat(nullptr);
    const PeerDisplay f = peerDisplay(ghost.car(), flat, own.time());
    EXPECT_FALSE(f.gapS.has_value());
    EXPECT_EQ(f.hudLine, "peer: lap 1");
}

}  // namespace
}  // namespace hd
