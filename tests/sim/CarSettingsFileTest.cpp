#include "sim/CarSettingsFile.h"

#include <gtest/gtest.h>

#include <numbers>

#include "SimTestUtil.h"

namespace hd {
namespace {

TEST(CarSettingsFile, ShippedCompactMatchesTheBuiltInDefaults) {
    auto s = loadCarSettings(test::dataDir() / "assets/cars/compact.json");
    ASSERT_TRUE(s) << s.error();
    const CarSettings d;
    EXPECT_FLOAT_EQ(s->massKg, d.massKg);
    EXPECT_NEAR(s->steerLockRad, d.steerLockRad, 1e-4f);
    EXPECT_NEAR(s->reverseSpeedCapMps, d.reverseSpeedCapMps, 1e-5f);
    ASSERT_EQ(s->torqueCurve.size(), d.torqueCurve.size());
    for (std::size_t i = 0; i < d.torqueCurve.size(); ++i) {
        EXPECT_FLOAT_EQ(s->torqueCurve[i].rpm, d.torqueCurve[i].rpm);
        EXPECT_FLOAT_EQ(s->torqueCurve[i].torqueNm, d.torqueCurve[i].torqueNm);
    }
    EXPECT_EQ(s->gearRatios, d.gearRatios);
}

TEST(CarSettingsFile, OverridesAndConvertsUnits) {
    auto s = parseCarSettings(R"({"mass_kg": 1500, "steer_lock_deg": 30, "reverse_speed_cap_kmh": 36})", "car.json");
    ASSERT_TRUE(s) << s.error();
    EXPECT_FLOAT_EQ(s->massKg, 1500.0f);
    EXPECT_NEAR(s->steerLockRad, 30.0f * std::numbers::pi_v<float> / 180.0f, 1e-6f);
    EXPECT_NEAR(s->reverseSpeedCapMps, 10.0f, 1e-5f);
    EXPECT_FLOAT_EQ(s->wheelbaseM, CarSettings{}.wheelbaseM);  // untouched fields keep their defaults
}

TEST(CarSettingsFile, ErrorsNameFileAndField) {
    auto bad = [](std::string_view text) {
        auto s = parseCarSettings(text, "car.json");
        EXPECT_FALSE(s);
        return s ? std::string() : s.error();
    };
    EXPECT_NE(bad(R"({"mass": 1200})").find("car.json: unknown field 'mass'"), std::string::npos);
    EXPECT_NE(bad(R"({"mass_kg": 12})").find("field 'mass_kg': expected 500..4000, got 12"), std::string::npos);
    EXPECT_NE(bad(R"({"mass_kg": "heavy"})").find("field 'mass_kg': expected a number"), std::string::npos);
    EXPECT_NE(bad(R"({"torque_curve": [[3000, 100], [2000, 100]]})").find("torque_curve[1]"), std::string::npos);
    EXPECT_NE(bad(R"({"gear_ratios": [3, 3.5]})").find("gear_ratios[1]"), std::string::npos);
    EXPECT_NE(bad("[1, 2]").find("expected a JSON object"), std::string::npos);
    EXPECT_NE(bad("{").find("car.json: line 1, column 2: not valid JSON"), std::string::npos);
    // Issue 11: overflow and repeated fields.
    EXPECT_EQ(bad(R"({"mass_kg": 1e400})"), "car.json: mass_kg (line 1, column 13): 1e400 does not fit a double (expected a finite number)");
    EXPECT_NE(bad(R"({"torque_curve": [[1000, 100], [2000, -1e999]]})").find("car.json: torque_curve[1][1] "), std::string::npos);
    EXPECT_NE(bad(R"({"mass_kg": 1200, "mass_kg": 1300})").find("car.json: line 1, column 27: field 'mass_kg' appears twice"),
              std::string::npos)
        << bad(R"({"mass_kg": 1200, "mass_kg": 1300})");
    auto missing = loadCarSettings("/no/car.json");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().find("/no/car.json: cannot open"), std::string::npos);
}

TEST(CarSettingsFile, AHeavierCarAcceleratesMoreSlowly) {
    auto heavy = parseCarSettings(R"({"mass_kg": 1800})", "car.json");
    ASSERT_TRUE(heavy);
    auto timeTo100 = [](const CarSettings& car) {
        SimulationSettings s;
        s.car = car;
        Simulation sim(nullptr, s);
        test::simulateUntil(sim, 30.0, test::throttle(1.0f), [](const Simulation& x) { return test::speedKmh(x) >= 100.0f; });
        return sim.time();
    };
    EXPECT_GT(timeTo100(*heavy), timeTo100(CarSettings{}) + 1.5);
}

}  // namespace
}  // namespace hd
