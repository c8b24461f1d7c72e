// Small exact tests of the pure pieces: lap timer, speed hold, fixed timestep, powertrain, pedal logic.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/FixedTimestep.h"
#include "sim/LapTimer.h"
#include "sim/PedalLogic.h"
#include "sim/Powertrain.h"
#include "sim/SpeedHold.h"

namespace hd {
namespace {

// --- LapTimer ----------------------------------------------------------------------------------

// Drives the timer from s0 forward by `metres` in steps of 1 m, one step per 0.1 s starting at *t.
void advance(LapTimer& lt, double& t, double& s, double metres, double length) {
    for (double d = 0; d < metres; d += 1.0) {
        s = std::fmod(s + 1.0, length);
        t += 0.1;
        lt.update(t, s);
    }
}

TEST(LapTimer, FirstCrossingStartsLapOneThenFullLapsCount) {
    LapTimer lt(100.0, {25.0, 50.0, 75.0});
    double t = 0, s = 95.0;
    lt.update(t, s);
    EXPECT_EQ(lt.lap(), 0);
    advance(lt, t, s, 5, 100.0);  // crosses s = 0 at t = 0.5
    EXPECT_EQ(lt.lap(), 1);
    EXPECT_NEAR(lt.lapTime(t), 0.0, 1e-9);
    advance(lt, t, s, 100, 100.0);  // one lap: 100 steps of 0.1 s
    EXPECT_EQ(lt.lap(), 2);
    ASSERT_EQ(lt.lapTimes().size(), 1u);
    EXPECT_NEAR(lt.lapTimes()[0], 10.0, 1e-9);
    EXPECT_NEAR(*lt.bestLap(), 10.0, 1e-9);
    EXPECT_EQ(lt.nextCheckpoint(), 0u);
    advance(lt, t, s, 30, 100.0);
    EXPECT_EQ(lt.nextCheckpoint(), 1u);
}

TEST(LapTimer, ShortCutMissingACheckpointDoesNotCount) {
    LapTimer lt(100.0, {25.0, 50.0, 75.0});
    double t = 0, s = 99.0;
    lt.update(t, s);
    advance(lt, t, s, 2, 100.0);  // lap 1 starts
    advance(lt, t, s, 40, 100.0); // past checkpoint 25 only
    // Teleport across the middle: no crossing is counted for a jump of more than a quarter lap.
    s = 90.0;
    lt.update(t, s);
    EXPECT_EQ(lt.nextCheckpoint(), 1u);
    advance(lt, t, s, 15, 100.0);  // crosses the line with checkpoints 50 and 75 missing
    EXPECT_TRUE(lt.lastLapInvalid());
    EXPECT_TRUE(lt.lapTimes().empty());
    EXPECT_EQ(lt.lap(), 1);
}

TEST(LapTimer, DrivingBackwardsOverTheLineCountsNothing) {
    LapTimer lt(100.0, {50.0});
    lt.update(0.0, 2.0);
    lt.update(0.1, 1.0);
    lt.update(0.2, 99.5);
    EXPECT_EQ(lt.lap(), 0);
    EXPECT_FALSE(lt.bestLap());
}

// --- SpeedHold ---------------------------------------------------------------------------------

TEST(SpeedHold, ThrottleBelowBrakeAboveNothingExtraAtTarget) {
    SpeedHold h;
    h.engage(16.0f);
    EXPECT_FLOAT_EQ(h.target(), 16.0f);
    const PedalCommand slow = h.update(14.0f, 1.0f / 240);
    EXPECT_GT(slow.throttle, 0.5f);
    EXPECT_EQ(slow.brake, 0.0f);
    h.engage(16.0f);
    const PedalCommand fast = h.update(19.0f, 1.0f / 240);
    EXPECT_EQ(fast.throttle, 0.0f);
    EXPECT_GT(fast.brake, 0.0f);
    h.engage(16.0f);
    const PedalCommand on = h.update(16.0f, 1.0f / 240);
    EXPECT_EQ(on.throttle, 0.0f);
    EXPECT_EQ(on.brake, 0.0f);
}

TEST(SpeedHold, IntegralRemovesSteadyErrorAndIsBounded) {
    SpeedHoldGains g;
    SpeedHold h(g);
    h.engage(20.0f);
    PedalCommand c;
    for (int i = 0; i < 240 * 100; ++i) c = h.update(19.9f, 1.0f / 240);  // stuck just below target
    // P alone would give 0.6 * 0.1 = 0.06; the integral adds up to its clamp.
    EXPECT_NEAR(c.throttle, g.kp * 0.1f + g.integralMax, 1e-4f);
}

TEST(SpeedHold, HoldingStandstillIsFullBrake) {
    SpeedHold h;
    h.engage(0.0f);
    const PedalCommand c = h.update(0.0f, 1.0f / 240);
    EXPECT_EQ(c.brake, 1.0f);
    EXPECT_EQ(c.throttle, 0.0f);
}

// --- FixedTimestep -----------------------------------------------------------------------------

TEST(FixedTimestep, AccumulatesWholeTicksAndReportsAlpha) {
    FixedTimestep ts(0.01, 5);
    EXPECT_EQ(ts.advance(0.025), 2);
    EXPECT_NEAR(ts.alpha(), 0.5, 1e-9);
    EXPECT_EQ(ts.advance(0.004), 0);
    EXPECT_NEAR(ts.alpha(), 0.9, 1e-9);
    EXPECT_EQ(ts.advance(0.001), 1);
    EXPECT_NEAR(ts.alpha(), 0.0, 1e-9);
}

TEST(FixedTimestep, CapsCatchUpAndDropsTheBacklog) {
    FixedTimestep ts(0.01, 4);
    EXPECT_EQ(ts.advance(0.1053), 4);  // 10 ticks due, 4 run, 6 dropped
    EXPECT_NEAR(ts.droppedS(), 0.06, 1e-9);
    EXPECT_NEAR(ts.alpha(), 0.53, 1e-6);
    EXPECT_EQ(ts.advance(0.0), 0);
}

TEST(FixedTimestep, BadWallTimesCountAsNothingOrOneSecond) {
    FixedTimestep ts(1.0 / 64, 1000);  // a binary fraction, so 1 s is exactly 64 ticks
    EXPECT_EQ(ts.advance(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(ts.advance(-5.0), 0);
    EXPECT_EQ(ts.advance(std::numeric_limits<double>::infinity()), 64);
    EXPECT_TRUE(std::isfinite(ts.alpha()));
}

// --- Powertrain --------------------------------------------------------------------------------

TEST(Powertrain, TorqueCurveInterpolatesAndCutsAtTheEnd) {
    CarSettings s;
    Powertrain p(s);
    EXPECT_FLOAT_EQ(p.fullLoadTorque(2000.0f), 200.0f);
    EXPECT_FLOAT_EQ(p.fullLoadTorque(4500.0f), 191.5f);
    EXPECT_FLOAT_EQ(p.fullLoadTorque(500.0f), 110.0f);
    EXPECT_FLOAT_EQ(p.fullLoadTorque(7000.0f), 0.0f);
    // Peak power ~96 kW: P = T * omega.
    const float kw = p.fullLoadTorque(5500.0f) * 5500.0f * 2.0f * 3.14159265f / 60.0f / 1000.0f;
    EXPECT_NEAR(kw, 96.0f, 1.5f);
}

TEST(Powertrain, UpshiftsAsSpeedRisesAtFullThrottle) {
    CarSettings s;
    Powertrain p(s);
    int gear = 1;
    int shifts = 0;
    for (float v = 0.0f; v < 55.0f; v += 0.05f) {
        const PowertrainOutput o = p.update(1.0f, false, v, 1.0f / 60);
        if (o.gear != gear) ++shifts;
        EXPECT_GE(o.gear, gear);  // never downshifts while accelerating flat out
        gear = o.gear;
        EXPECT_LE(o.engineRpm, s.redlineRpm + 200.0f);
    }
    EXPECT_GE(gear, 4);
    EXPECT_GE(shifts, 3);
}

TEST(Powertrain, ReverseDriveFadesToZeroAtTheCap) {
    CarSettings s;
    Powertrain p(s);
    EXPECT_LT(p.update(1.0f, true, 0.0f, 0.01f).driveForceN, -1000.0f);
    EXPECT_EQ(p.update(1.0f, true, -s.reverseSpeedCapMps, 0.01f).driveForceN, 0.0f);
    EXPECT_EQ(p.update(1.0f, true, 3.0f, 0.01f).driveForceN, 0.0f);  // rolling forwards: no reverse drive
    EXPECT_EQ(p.update(1.0f, true, 0.0f, 0.01f).gear, -1);
}

// --- PedalLogic --------------------------------------------------------------------------------

TEST(PedalLogic, ZonesMapToPedals) {
    PedalLogic p;
    Controls c;
    c.zone = PedalZone::Forward;
    EXPECT_FLOAT_EQ(p.update(c, 5.0f, 0.01f).throttle, 1.0f);
    c.throttle = 0.4f;
    EXPECT_FLOAT_EQ(p.update(c, 5.0f, 0.01f).throttle, 0.4f);
    EXPECT_FLOAT_EQ(p.update(c, -2.0f, 0.01f).brake, 1.0f);  // rolling back: stop first
    c = Controls{};
    c.zone = PedalZone::Brake;
    EXPECT_FLOAT_EQ(p.update(c, 10.0f, 0.01f).brake, 1.0f);
    c.zone = PedalZone::Reverse;
    AppliedPedals r = p.update(c, 5.0f, 0.01f);
    EXPECT_FLOAT_EQ(r.brake, 1.0f);
    EXPECT_FALSE(r.reverse);
    r = p.update(c, 0.0f, 0.01f);
    EXPECT_TRUE(r.reverse);
    EXPECT_FLOAT_EQ(r.throttle, 1.0f);
    c.zone = PedalZone::Neutral;
    p.update(c, 12.0f, 0.01f);
    EXPECT_FLOAT_EQ(p.speedHold().target(), 12.0f);
    p.update(c, 15.0f, 0.01f);  // staying in Neutral keeps the captured target
    EXPECT_FLOAT_EQ(p.speedHold().target(), 12.0f);
    c = Controls{};
    c.throttle = 0.3f;
    c.brake = 0.2f;
    c.reverse = true;
    const AppliedPedals n = p.update(c, 0.0f, 0.01f);
    EXPECT_FLOAT_EQ(n.throttle, 0.3f);
    EXPECT_FLOAT_EQ(n.brake, 0.2f);
    EXPECT_TRUE(n.reverse);
}

}  // namespace
}  // namespace hd
