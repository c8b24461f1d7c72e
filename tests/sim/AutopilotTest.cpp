// The autopilot drives three full laps of the default circuit without leaving the track.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "SimTestUtil.h"
#include "sim/Autopilot.h"

namespace hd {
namespace {

TEST(Autopilot, CompletesThreeLapsOfTheDefaultCircuitOnTrack) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation sim(track);
    Autopilot ap(*track, sim.settings().car);
    long offTrackTicks = 0, grassTicks = 0, barrierTicks = 0;
    float maxLateral = 0.0f, topSpeed = 0.0f, minUp = 1.0f;
    while (sim.laps().lapTimes().size() < 3 && sim.time() < 400.0) {
        sim.step(ap.drive(sim.car(), sim.trackStatus().projection));
        const TrackStatus& st = sim.trackStatus();
        if (!st.onTrack) ++offTrackTicks;
        for (Surface s : st.wheelSurface)
            if (s == Surface::Grass) {
                ++grassTicks;
                break;
            }
        if (st.touchingBarrier) ++barrierTicks;
        maxLateral = std::max(maxLateral, std::abs(st.projection.lateral));
        topSpeed = std::max(topSpeed, sim.car().speedMps);
        minUp = std::min(minUp, (sim.car().orientation * glm::vec3(0, 1, 0)).y);
    }
    const auto& laps = sim.laps().lapTimes();
    ASSERT_EQ(laps.size(), 3u) << "after " << sim.time() << " s";
    for (std::size_t i = 0; i < laps.size(); ++i) std::printf("[measured] autopilot lap %zu: %.3f s\n", i + 1, laps[i]);
    const double maxTiltDeg = std::acos(static_cast<double>(minUp)) * 180.0 / 3.14159265358979;
    std::printf("[measured] autopilot best lap %.3f s, top speed %.1f km/h, max |lateral| %.2f m (asphalt half width %.1f m), "
                "max body tilt %.1f deg\n",
                *sim.laps().bestLap(), topSpeed * 3.6, maxLateral, track->definition().halfWidth, maxTiltDeg);
    EXPECT_LT(maxTiltDeg, 10.0);  // roll and pitch stay small: no rollover, no wheel lift
    EXPECT_EQ(offTrackTicks, 0);
    EXPECT_EQ(grassTicks, 0);
    EXPECT_EQ(barrierTicks, 0);
    EXPECT_LT(maxLateral, track->definition().halfWidth);
    EXPECT_FALSE(sim.laps().lastLapInvalid());
    // A 1.4 km lap at a sensible pace for a 96 kW compact driven with a margin: 60-100 s.
    for (double t : laps) {
        EXPECT_GT(t, 60.0);
        EXPECT_LT(t, 100.0);
    }
    EXPECT_GT(topSpeed * 3.6f, 120.0f);  // it uses the long straight
}

TEST(Autopilot, SpeedProfileSlowsForTheHairpinAndIsFastOnTheStraight) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Autopilot ap(*track, CarSettings{});
    float slowest = 1e9f, fastest = 0.0f;
    for (float v : ap.speedProfile()) {
        slowest = std::min(slowest, v);
        fastest = std::max(fastest, v);
    }
    // Hairpin radius ~13.6 m at 6.5 m/s^2: sqrt(6.5 * 13.6) = 9.4 m/s.
    EXPECT_LT(slowest, 11.0f);
    EXPECT_GT(slowest, 7.0f);
    EXPECT_FLOAT_EQ(fastest, AutopilotSettings{}.maxSpeedMps);
}

}  // namespace
}  // namespace hd
