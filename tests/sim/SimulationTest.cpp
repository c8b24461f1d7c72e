// Simulation behaviour on the circuit: guarded inputs, reset-to-track, barriers, surfaces, telemetry.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "SimTestUtil.h"
#include "sim/Autopilot.h"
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

// The row as it was first written, with printf: the to_chars formatter must print the same bytes.
std::string printfTelemetryRow(const Simulation& sim) {
    const CarState& c = sim.car();
    const double t = sim.time();
    const double yawDeg = static_cast<double>(c.yawRad) * 180.0 / std::numbers::pi;
    const std::string_view zone = toString(sim.appliedControls().zone);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.4f,%.4f,%.4f,%.*s,%d,%d,%.4f,%d", t,
                  static_cast<double>(c.position.x), static_cast<double>(c.position.y),
                  static_cast<double>(c.position.z), yawDeg, static_cast<double>(c.speedMps) * 3.6,
                  static_cast<double>(c.steerInput), static_cast<double>(c.throttle), static_cast<double>(c.brake),
                  static_cast<int>(zone.size()), zone.data(), c.gear, sim.laps().lap(), sim.laps().lapTime(t),
                  sim.trackStatus().onTrack ? 1 : 0);
    return buf;
}

TEST(Telemetry, RowsAreByteIdenticalToPrintfsOverALap) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    const Autopilot pilot(*track, sim.settings().car);
    std::ostringstream out;
    TelemetryWriter w(out, 0.0, sim.dt());
    std::string expected;
    long differing = 0;
    // Past the first lap, so lap and lap time change too; then reverse, for negative speeds and zone names.
    while (sim.laps().lapTimes().empty() && sim.time() < 200.0) {
        sim.step(pilot.drive(sim.car(), sim.trackStatus().projection));
        w.record(sim);
        expected += printfTelemetryRow(sim) + '\n';
        if (telemetryRow(sim) != printfTelemetryRow(sim) && differing++ == 0)
            ADD_FAILURE() << telemetryRow(sim) << "\nprintf:\n" << printfTelemetryRow(sim);
    }
    test::simulate(sim, 10.0, test::zone(PedalZone::Reverse, -0.5f), [&](const Simulation& s) {
        w.record(s);
        expected += printfTelemetryRow(s) + '\n';
    });
    EXPECT_EQ(differing, 0);
    EXPECT_FALSE(sim.laps().lapTimes().empty());
    EXPECT_LT(sim.car().speedMps, -1.0f);
    EXPECT_TRUE(out.str() == expected);
    EXPECT_EQ(w.rowsWritten(), sim.tick());
}

TEST(Telemetry, FormatFixedPrintsWhatPrintfPrints) {
    const auto check = [](double v, int decimals) {
        char mine[400];
        char ref[400];
        const char* end = formatFixed(mine, mine + sizeof mine, v, decimals);
        std::snprintf(ref, sizeof ref, "%.*f", decimals, v);
        const std::string got(mine, static_cast<std::size_t>(end - mine));
        return got == ref ? std::string() : got + " vs printf " + ref;
    };
    const double edges[] = {0.0, -0.0, 1e-5, -1e-5, 0.00005, -0.00005, 0.00015, 0.00025, 0.5, 1.5, 2.5, -2.5, 0.125,
                            9.99995, -9.99995, 99.9995, 123456.78905, 1e15, 4503599627370495.5, 9007199254740993.0, 1e300,
                            -1e300, std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(), static_cast<double>(std::numeric_limits<float>::max())};
    for (double v : edges)
        for (int d = 0; d <= 9; ++d) EXPECT_EQ(check(v, d), "") << v << " with " << d << " decimals";
    // Values of every magnitude a drive writes, many of them ties or near-ties at 3 and 4 decimals.
    std::uint64_t state = 0x9e3779b97f4a7c15u;
    const auto next = [&] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    };
    long differing = 0;
    for (int i = 0; i < 200000; ++i) {
        const double unit = static_cast<double>(next() >> 11) * 0x1p-53;  // [0, 1)
        const double magnitude = std::pow(10.0, static_cast<double>(next() % 12) - 5.0);
        double v = (unit - 0.5) * magnitude;
        if (i % 4 == 1) v = std::round(v * 1e4) / 1e4 + 0.00005;                   // near a tie at 4 decimals
        if (i % 4 == 2) v = static_cast<double>(static_cast<float>(v));           // a float, as most columns are
        if (i % 4 == 3) v = static_cast<double>(next() % 2000000) / 2000.0 - 500.0;  // exact halves at 3 decimals
        for (int d : {3, 4})
            if (const std::string diff = check(v, d); !diff.empty() && differing++ < 5) ADD_FAILURE() << diff;
    }
    EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace hd
