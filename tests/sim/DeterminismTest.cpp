// Same inputs, same trajectory: two fresh simulations fed the same Controls stream agree exactly on every
// tick, and their telemetry is byte-identical.

#include <gtest/gtest.h>

#include <sstream>

#include "SimTestUtil.h"
#include "sim/Autopilot.h"
#include "sim/DriveScript.h"
#include "sim/Telemetry.h"

namespace hd {
namespace {

bool sameState(const CarState& a, const CarState& b) {
    bool same = a.tick == b.tick && a.timeS == b.timeS && a.position == b.position && a.orientation == b.orientation &&
                a.velocity == b.velocity && a.yawRad == b.yawRad && a.speedMps == b.speedMps && a.steerRad == b.steerRad &&
                a.steerInput == b.steerInput && a.throttle == b.throttle && a.brake == b.brake && a.gear == b.gear &&
                a.engineRpm == b.engineRpm;
    for (std::size_t i = 0; i < 4; ++i) {
        const WheelState& u = a.wheels[i];
        const WheelState& v = b.wheels[i];
        same = same && u.position == v.position && u.orientation == v.orientation && u.steerRad == v.steerRad &&
               u.spinRad == v.spinRad && u.suspensionM == v.suspensionM && u.onGround == v.onGround;
    }
    return same;
}

TEST(Determinism, SameScriptGivesIdenticalStatesAndByteIdenticalTelemetry) {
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
    const double duration = script->lastEntryTime() + 4.0;
    long mismatches = 0;
    while (a.time() < duration) {
        const Controls c = script->at(a.time());
        a.step(c);
        b.step(script->at(b.time()));
        if (!sameState(a.car(), b.car())) ++mismatches;
        wa.record(a);
        wb.record(b);
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(ta.str().size(), 100000u);
    EXPECT_TRUE(ta.str() == tb.str()) << "telemetry differs";
    // The drive really did something: moved, turned, braked and reversed.
    EXPECT_GT(glm::length(a.car().position - glm::vec3(0, 0, -8)), 50.0f);
}

TEST(Determinism, AutopilotLapIsRepeatable) {
    auto track = test::defaultTrack();
    ASSERT_TRUE(track);
    auto run = [&] {
        Simulation sim(track);
        Autopilot ap(*track, sim.settings().car);
        std::ostringstream out;
        TelemetryWriter w(out, 0.1, sim.dt());
        while (sim.time() < 60.0) {
            sim.step(ap.drive(sim.car(), sim.trackStatus().projection));
            w.record(sim);
        }
        return out.str();
    };
    const std::string first = run();
    const std::string second = run();
    EXPECT_EQ(first.size(), second.size());
    EXPECT_TRUE(first == second);
}

}  // namespace
}  // namespace hd
