// Physics sanity against a real compact car (VW Golf class), each a scripted drive on flat ground.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "SimTestUtil.h"

namespace hd {
namespace {

using test::simulate;
using test::simulateUntil;
using test::speedKmh;

float horizontalDistance(const glm::vec3& a, const glm::vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

// Accelerates from rest at full throttle to targetKmh and returns the elapsed time, s.
double accelerateTo(Simulation& sim, float targetKmh) {
    const double t0 = sim.time();
    const bool reached = simulateUntil(sim, 60.0, test::throttle(1.0f), [&](const Simulation& s) { return speedKmh(s) >= targetKmh; });
    EXPECT_TRUE(reached) << "never reached " << targetKmh << " km/h";
    return sim.time() - t0;
}

TEST(PhysicsSanity, ZeroToHundredWithinTenPercentOfTheCarsOwn9p1Seconds) {
    Simulation sim(nullptr);
    const double t = accelerateTo(sim, 100.0f);
    std::printf("[measured] 0-100 km/h: %.2f s (gear %d at 100 km/h)\n", t, sim.car().gear);
    // The real car's figure (CarSettings.h): 9.1 s.
    EXPECT_GE(t, 9.1 * 0.9);
    EXPECT_LE(t, 9.1 * 1.1);
}

TEST(PhysicsSanity, TopSpeedIsThatOfA96kWCompact) {
    Simulation sim(nullptr);
    simulate(sim, 120.0, test::throttle(1.0f));
    std::printf("[measured] top speed after 120 s at full throttle: %.1f km/h (gear %d, %.0f rpm)\n", speedKmh(sim),
                sim.car().gear, sim.car().engineRpm);
    // A real 96 kW Golf-class car: ~205 km/h, limited by drag (Cd A = 0.66 m^2).
    EXPECT_GT(speedKmh(sim), 190.0f);
    EXPECT_LT(speedKmh(sim), 215.0f);
}

TEST(PhysicsSanity, HundredToZeroOnDryAsphaltWithin34To38Metres) {
    Simulation sim(nullptr);
    accelerateTo(sim, 100.0f);
    Controls brake;
    brake.brake = 1.0f;
    const glm::vec3 start = sim.car().position;
    const float fromKmh = speedKmh(sim);
    const double t0 = sim.time();
    ASSERT_TRUE(simulateUntil(sim, 20.0, brake, [](const Simulation& s) { return s.car().speedMps <= 0.01f; }));
    // The car crosses 100 km/h part-way through a tick, so it starts braking a few hundredths of a km/h
    // above it; the distance is scaled to exactly 100 km/h (d ~ v^2 at constant deceleration).
    const float measured = horizontalDistance(start, sim.car().position);
    const float d = measured * (100.0f / fromKmh) * (100.0f / fromKmh);
    std::printf("[measured] 100-0 km/h full brake: %.2f m in %.2f s (%.2f m from %.2f km/h)\n", d, sim.time() - t0, measured,
                fromKmh);
    // A modern compact with ABS on dry asphalt: 35-37 m (VW Golf 8: about 37 m).
    EXPECT_GE(d, 34.0f);
    EXPECT_LE(d, 38.0f);
}

TEST(PhysicsSanity, FullLockTurningCircleAt10KmhIs10To11p5Metres) {
    Simulation sim(nullptr);
    // Creep up to ~10 km/h, then hold it with the Neutral zone's speed hold at full right lock.
    ASSERT_TRUE(simulateUntil(sim, 10.0, test::throttle(0.3f), [](const Simulation& s) { return speedKmh(s) >= 10.0f; }));
    simulate(sim, 8.0, test::zone(PedalZone::Neutral, 1.0f));  // settle on the circle
    // Outer front wheel (front-left in a right turn) traces the kerb-to-kerb turning circle. Its diameter
    // is the largest distance between two points of its path over one full revolution.
    std::vector<glm::vec3> path;
    simulate(sim, 6.0, test::zone(PedalZone::Neutral, 1.0f), [&](const Simulation& s) { path.push_back(s.car().wheels[0].position); });
    float diameter = 0.0f;
    for (std::size_t i = 0; i < path.size(); i += 4)
        for (std::size_t j = i; j < path.size(); j += 4) diameter = std::max(diameter, horizontalDistance(path[i], path[j]));
    std::printf("[measured] full-lock turning circle (outer front wheel) at %.1f km/h: %.2f m\n", speedKmh(sim), diameter);
    EXPECT_NEAR(speedKmh(sim), 10.0f, 1.5f);
    // Kerb to kerb; the Golf Mk7's is 11.1 m.
    EXPECT_GE(diameter, 10.0f);
    EXPECT_LE(diameter, 11.5f);
}

TEST(PhysicsSanity, AtRestDriftUnder1cmOver60sAndNoJitter) {
    Simulation sim(nullptr);
    const glm::vec3 start = sim.car().position;
    float maxDrift = 0.0f;
    float maxHorizontal = 0.0f;
    float maxTickMove = 0.0f;  // largest per-tick displacement after the first second, m
    float maxTickTurn = 0.0f;  // largest per-tick rotation after the first second, rad
    simulate(sim, 60.0, Controls{}, [&](const Simulation& s) {
        maxDrift = std::max(maxDrift, glm::length(s.car().position - start));
        maxHorizontal = std::max(maxHorizontal, horizontalDistance(s.car().position, start));
        if (s.time() > 1.0) {
            maxTickMove = std::max(maxTickMove, glm::length(s.car().position - s.previousCar().position));
            const float d = std::min(1.0f, std::abs(glm::dot(s.car().orientation, s.previousCar().orientation)));
            maxTickTurn = std::max(maxTickTurn, 2.0f * std::acos(d));
        }
    });
    // Bullet's CarState::velocity reads +g*dt vertically at rest (the vehicle's suspension impulse is
    // applied after integration), so jitter is judged from the motion between ticks instead.
    std::printf("[measured] at rest 60 s: max displacement %.3g m (horizontal %.3g m; the rest is the springs settling "
                "in the first second); after 1 s max per-tick move %.3g m, turn %.3g rad\n",
                maxDrift, maxHorizontal, maxTickMove, maxTickTurn);
    EXPECT_LT(maxDrift, 0.01f);
    EXPECT_LT(maxHorizontal, 0.001f);
    EXPECT_LT(maxTickMove / sim.dt(), 1e-3);  // nothing moves faster than 1 mm/s once settled
    EXPECT_LT(maxTickTurn / sim.dt(), 1e-3);
}

TEST(PhysicsSanity, NeutralAt60HoldsWithin58To62For10s) {
    Simulation sim(nullptr);
    accelerateTo(sim, 60.0f);
    float lo = 1e9f, hi = -1e9f;
    simulate(sim, 10.0, test::zone(PedalZone::Neutral), [&](const Simulation& s) {
        lo = std::min(lo, speedKmh(s));
        hi = std::max(hi, speedKmh(s));
    });
    std::printf("[measured] Neutral from 60 km/h, 10 s: %.2f..%.2f km/h\n", lo, hi);
    ASSERT_TRUE(std::isfinite(lo) && std::isfinite(hi));
    EXPECT_GT(sim.car().position.z, 150.0f);  // it kept moving
    EXPECT_GE(lo, 58.0f);
    EXPECT_LE(hi, 62.0f);
}

TEST(PhysicsSanity, ReverseReachesItsCapAndNoMore) {
    Simulation sim(nullptr);
    float fastest = 0.0f;
    simulate(sim, 15.0, test::zone(PedalZone::Reverse), [&](const Simulation& s) { fastest = std::min(fastest, speedKmh(s)); });
    const float cap = sim.settings().car.reverseSpeedCapMps * 3.6f;
    std::printf("[measured] Reverse zone 15 s: fastest %.2f km/h backwards (cap %.1f), final %.2f km/h, gear %d\n",
                -fastest, cap, speedKmh(sim), sim.car().gear);
    EXPECT_EQ(sim.car().gear, -1);
    EXPECT_GE(-fastest, cap - 1.0f);
    EXPECT_LE(-fastest, cap + 0.05f);
    EXPECT_LT(sim.car().position.z, -20.0f);  // it really drove backwards (start faces +Z)
}

TEST(PhysicsSanity, ForwardZoneAccelerates_BrakeZoneStopsAndStays) {
    Simulation sim(nullptr);
    simulate(sim, 5.0, test::zone(PedalZone::Forward));
    EXPECT_GT(speedKmh(sim), 50.0f);
    ASSERT_TRUE(simulateUntil(sim, 10.0, test::zone(PedalZone::Brake), [](const Simulation& s) { return std::abs(s.car().speedMps) < 0.01f; }));
    // The body rocks back on its springs after the stop (a centimetre or two at the roof); the tyres hold.
    simulate(sim, 2.0, test::zone(PedalZone::Brake));
    const glm::vec3 stopped = sim.car().position;
    simulate(sim, 10.0, test::zone(PedalZone::Brake));
    EXPECT_LT(horizontalDistance(stopped, sim.car().position), 0.001f);
}

TEST(PhysicsSanity, SteerRightTurnsRight) {
    Simulation sim(nullptr);
    simulate(sim, 3.0, test::zone(PedalZone::Forward));
    Controls c = test::zone(PedalZone::Neutral, 0.3f);
    simulate(sim, 2.0, c);
    // Heading +Z, right is -X, and yaw decreases.
    EXPECT_LT(sim.car().yawRad, -0.2f);
    EXPECT_LT(sim.car().position.x, -1.0f);
}

}  // namespace
}  // namespace hd
