// Simulation behaviour on the circuit: guarded inputs, reset-to-track, barriers, surfaces, telemetry.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "SimTestUtil.h"
#include "sim/Telemetry.h"

namespace hd {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(Simulation, NonFiniteAndOutOfRangeControlsNeverReachBullet) {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    constexpr float kInf = std::numeric_limits<float>::infinity();
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation dirty(track);
    Simulation clean(track);
    const Controls bad[] = {
        {kNaN, kInf, -kInf, false, PedalZone::None, 0},
        {kInf, 5.0f, kNaN, true, PedalZone::None, 0},
        {-3.0f, 1.0f, 0.0f, false, static_cast<PedalZone>(99), 0},
        {0.2f, -kInf, 7.0f, false, PedalZone::Forward, 0},
    };
    for (int i = 0; i < 240 * 8; ++i) {
        const Controls& c = bad[(i / 240) % 4];
        dirty.step(c);
        clean.step(sanitized(c));
        ASSERT_TRUE(isValid(dirty.appliedControls())) << serialize(dirty.appliedControls());
        ASSERT_TRUE(finite(dirty.car().position) && finite(dirty.car().velocity)) << "tick " << i;
        ASSERT_TRUE(std::isfinite(dirty.car().speedMps));
    }
    // Sanitizing happens before anything else: the dirty run equals a run fed clean controls.
    EXPECT_EQ(dirty.car().position, clean.car().position);
    EXPECT_EQ(dirty.car().orientation, clean.car().orientation);
    EXPECT_GT(glm::length(dirty.car().position - glm::vec3(0, 0, -8)), 5.0f);  // and it did move
}

TEST(Simulation, ResetToTrackPutsTheCarOnTheCentreLineAtRest) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    Controls c;
    c.zone = PedalZone::Forward;
    test::simulate(sim, 6.0, c);
    c.steer = -0.35f;  // swerve left onto the grass
    bool wasOff = test::simulateUntil(sim, 6.0, c, [](const Simulation& s) { return !s.trackStatus().onTrack; });
    ASSERT_TRUE(wasOff);
    sim.resetToTrack();
    const TrackStatus& st = sim.trackStatus();
    EXPECT_LT(std::abs(st.projection.lateral), 0.05f);
    EXPECT_TRUE(st.onTrack);
    EXPECT_EQ(sim.car().speedMps, 0.0f);
    const TrackSample here = track->sampleAt(st.projection.s);
    const glm::vec3 fwd = sim.car().orientation * glm::vec3(0, 0, 1);
    EXPECT_GT(glm::dot(fwd, here.tangent), 0.999f);
    // And it settles there: two seconds later it has not moved more than a centimetre.
    const glm::vec3 p = sim.car().position;
    test::simulate(sim, 2.0, Controls{});
    EXPECT_LT(glm::length(sim.car().position - p), 0.01f);
}

TEST(Simulation, BarriersStopTheCar) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    Controls c;
    c.zone = PedalZone::Forward;
    test::simulate(sim, 4.0, c);
    c.steer = 0.25f;  // turn right into the main straight's right-hand barrier
    bool touched = false;
    float maxOut = 0.0f;
    test::simulate(sim, 6.0, c, [&](const Simulation& s) {
        touched = touched || s.trackStatus().touchingBarrier;
        maxOut = std::max(maxOut, -s.trackStatus().projection.lateral);
    });
    EXPECT_TRUE(touched);
    // The centre of mass never gets past the wall (barrier offset minus half the body width, with slack).
    EXPECT_LT(maxOut, track->samples().front().barrierOffset);
    EXPECT_TRUE(finite(sim.car().position));
}

TEST(Simulation, GrassHasMoreDragThanAsphalt) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    // Drive along the main straight holding a lateral offset (a small steering controller on the offset
    // and heading), then coast for 3 s and compare the speed lost.
    auto coastAt = [&](float targetLateral, int* wheelsOnGrass) {
        Simulation sim(track);
        auto hold = [&](Controls c) {
            const TrackStatus& st = sim.trackStatus();
            const glm::vec3 fwd = sim.car().orientation * glm::vec3(0, 0, 1);
            const float headingLeft = glm::dot(fwd, track->sampleAt(st.projection.s).left);
            c.steer = std::clamp(0.05f * (st.projection.lateral - targetLateral) + 1.5f * headingLeft, -0.3f, 0.3f);
            return c;
        };
        Controls go;
        go.throttle = 0.6f;
        while (sim.time() < 8.0) sim.step(hold(go));
        const float v0 = sim.car().speedMps;
        *wheelsOnGrass = 0;
        while (sim.time() < 11.0) {
            sim.step(hold(Controls{}));
            for (Surface w : sim.trackStatus().wheelSurface) *wheelsOnGrass += w == Surface::Grass;
        }
        return v0 - sim.car().speedMps;
    };
    int grassOnAsphaltRun = 0, grassOnGrassRun = 0;
    const float asphaltLoss = coastAt(0.0f, &grassOnAsphaltRun);
    const float grassLoss = coastAt(-8.5f, &grassOnGrassRun);  // middle of the right-hand run-off
    std::printf("[measured] 3 s coast from ~70 km/h: speed lost %.2f m/s on asphalt, %.2f m/s on grass\n", asphaltLoss, grassLoss);
    EXPECT_EQ(grassOnAsphaltRun, 0);
    EXPECT_EQ(grassOnGrassRun, 4 * 3 * 240);  // all four wheels on the grass throughout
    EXPECT_GT(grassLoss, asphaltLoss + 1.0f);  // Crr 0.07 vs 0.012: ~0.57 m/s^2 more over 3 s
}

TEST(Simulation, DebugDrawDescribesWheelsVelocityAndTrackLink) {
    struct Recorder final : DebugDraw {
        int lines = 0;
        bool allFinite = true;
        void line(const glm::vec3& a, const glm::vec3& b, const glm::vec3&) override {
            ++lines;
            allFinite = allFinite && finite(a) && finite(b);
        }
    };
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    test::simulate(sim, 2.0, test::zone(PedalZone::Forward));
    Recorder r;
    sim.drawDebug(r);
    EXPECT_EQ(r.lines, 6);  // four wheel rays, velocity, centre-line link
    EXPECT_TRUE(r.allFinite);
    Simulation flat(nullptr);
    Recorder f;
    flat.drawDebug(f);
    EXPECT_EQ(f.lines, 5);
}

TEST(Telemetry, HeaderIsExactAndRowsFollowTheInterval) {
    EXPECT_EQ(kTelemetryHeader, "t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,gear,lap,lap_time_s,on_track");
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    std::ostringstream out;
    TelemetryWriter w(out, 0.5, sim.dt());
    w.writeHeader();
    w.record(sim);
    test::simulate(sim, 10.0, test::zone(PedalZone::Forward), [&](const Simulation& s) { w.record(s); });
    EXPECT_EQ(w.rowsWritten(), 21u);  // t = 0, 0.5, ..., 10
    std::istringstream in(out.str());
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, kTelemetryHeader);
    int rows = 0;
    std::string last;
    while (std::getline(in, line)) {
        ++rows;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13) << line;
        last = line;
    }
    EXPECT_EQ(rows, 21);
    EXPECT_NE(last.find(",forward,"), std::string::npos) << last;
    EXPECT_EQ(last.substr(0, 8), "10.0000,");
}

}  // namespace
}  // namespace hd
