// Same inputs, same trajectory: two fresh simulations fed the same Controls stream agree exactly on every
// tick: CarState's defaulted operator== (every field, wheels included) and a full-precision trace of the
// whole observable state (StateTrace.h: hexfloats, so even -0 vs +0 would show). The same check across
// two separate processes is sim_drive_trace, run twice by CTest (tests/sim/CMakeLists.txt).

#include <gtest/gtest.h>

#include <sstream>

#include "SimTestUtil.h"
#include "StateTrace.h"
#include "sim/Autopilot.h"
#include "sim/DriveScript.h"
#include "sim/Telemetry.h"

namespace hd {
namespace {

// Steps a and b in lock step for `seconds`, each with its own driver, and counts the ticks whose state
// differs; the first difference is reported with both traces.
template <class DriverA, class DriverB>
long lockStepMismatches(Simulation& a, Simulation& b, double seconds, DriverA driveA, DriverB driveB) {
    long mismatches = 0;
    while (a.time() < seconds) {
        a.step(driveA(a));
        b.step(driveB(b));
        const std::string ta = test::tickTrace(a);
        const std::string tb = test::tickTrace(b);
        const bool same = a.car() == b.car() && a.appliedControls() == b.appliedControls() && ta == tb;
        if (!same && mismatches++ == 0) ADD_FAILURE() << "first difference at tick " << a.tick() << ":\n" << ta << tb;
    }
    return mismatches;
}

TEST(Determinism, CarStateEqualityComparesEveryField) {
    const CarState base;
    EXPECT_TRUE(base == CarState{});
    CarState c = base;
    c.engineRpm = 1.0f;
    EXPECT_FALSE(c == base);
    c = base;
    c.wheels[3].onGround = true;
    EXPECT_FALSE(c == base);
    c = base;
    c.wheels[2].orientation.w = 0.5f;
    EXPECT_FALSE(c == base);
}

TEST(Determinism, ScriptedDriveIsBitIdenticalEveryTickAndItsTelemetryByteIdentical) {
    auto script = DriveScript::load(test::dataDir() / "tests/sim/data/lap_mix.json");
    ASSERT_TRUE(script) << script.error();
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);

    Simulation a(track);
    Simulation b(track);
    std::ostringstream ta, tb;
    TelemetryWriter wa(ta, 0.0, a.dt()), wb(tb, 0.0, b.dt());
    wa.writeHeader();
    wb.writeHeader();
    const auto drive = [&](Simulation& sim) { return script->at(sim.time()); };
    const auto driveAndRecord = [&](TelemetryWriter& w) {
        return [&, w = &w](Simulation& sim) {
            w->record(sim);
            return drive(sim);
        };
    };
    EXPECT_EQ(lockStepMismatches(a, b, script->lastEntryTime() + 4.0, driveAndRecord(wa), driveAndRecord(wb)), 0);
    EXPECT_GT(ta.str().size(), 100000u);
    EXPECT_TRUE(ta.str() == tb.str()) << "telemetry differs";
    // The drive really did something: moved, turned, braked and reversed.
    EXPECT_GT(glm::length(a.car().position - glm::vec3(0, 0, -8)), 50.0f);
}

TEST(Determinism, AutopilotDriveIsBitIdenticalEveryTick) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    Simulation a(track);
    Simulation b(track);
    const Autopilot pa(*track, a.settings().car);
    const Autopilot pb(*track, b.settings().car);
    const auto drive = [](const Autopilot& p) {
        return [&p](Simulation& sim) { return p.drive(sim.car(), sim.trackStatus().projection); };
    };
    EXPECT_EQ(lockStepMismatches(a, b, 90.0, drive(pa), drive(pb)), 0);
    // The autopilot really lapped the circuit at speed.
    EXPECT_GE(a.laps().lapTimes().size(), 1u);
}

TEST(Determinism, ASimulationBuiltLaterIsBitIdenticalToOneThatAlreadyRan) {
    // A fresh world after another one has run in the same process (Bullet keeps no state between worlds).
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    std::string first;
    {
        Simulation sim(track);
        const Autopilot p(*track, sim.settings().car);
        while (sim.time() < 20.0) {
            sim.step(p.drive(sim.car(), sim.trackStatus().projection));
            first += test::tickTrace(sim);
        }
    }
    Simulation other(track);
    test::simulate(other, 5.0, test::throttle(1.0f));
    Simulation sim(track);
    const Autopilot p(*track, sim.settings().car);
    std::string second;
    while (sim.time() < 20.0) {
        sim.step(p.drive(sim.car(), sim.trackStatus().projection));
        second += test::tickTrace(sim);
    }
    EXPECT_EQ(first.size(), second.size());
    EXPECT_TRUE(first == second);
}

}  // namespace
}  // namespace hd
