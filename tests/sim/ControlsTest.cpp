#include "sim/Controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hd {
namespace {

TEST(Controls, PedalZoneNamesRoundTrip) {
    for (PedalZone z : {PedalZone::None, PedalZone::Forward, PedalZone::Neutral, PedalZone::Brake, PedalZone::Reverse})
        EXPECT_EQ(parsePedalZone(toString(z)), z);
    EXPECT_EQ(parsePedalZone("Forward"), std::nullopt);
    EXPECT_EQ(parsePedalZone(""), std::nullopt);
}

TEST(Controls, SanitizedClampsRangesAndZeroesNonFinite) {
    Controls c;
    c.steer = 3.0f;
    c.throttle = -1.0f;
    c.brake = std::numeric_limits<float>::quiet_NaN();
    Controls s = sanitized(c);
    EXPECT_EQ(s.steer, 1.0f);
    EXPECT_EQ(s.throttle, 0.0f);
    EXPECT_EQ(s.brake, 0.0f);
    EXPECT_FALSE(isValid(c));
    EXPECT_TRUE(isValid(s));

    c.steer = -std::numeric_limits<float>::infinity();
    EXPECT_EQ(sanitized(c).steer, 0.0f);
    c.zone = static_cast<PedalZone>(42);
    EXPECT_EQ(sanitized(c).zone, PedalZone::None);
}

TEST(Controls, SerializeRoundTripsExactly) {
    Controls c;
    c.tick = 123456;
    c.steer = -0.1f;  // not exactly representable: the text form must still round-trip
    c.throttle = 1.0f / 3.0f;
    c.brake = 0.0f;
    c.reverse = true;
    c.zone = PedalZone::Neutral;
    const std::string text = serialize(c);
    auto back = deserialize(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_EQ(*back, c);
}

TEST(Controls, DeserializeRejectsMalformedText) {
    std::string error;
    EXPECT_FALSE(deserialize("tick=1 steer=0 throttle=0 brake=0 reverse=0", &error));
    EXPECT_NE(error.find("expected 6 fields"), std::string::npos) << error;
    EXPECT_FALSE(deserialize("tick=1 steer=abc throttle=0 brake=0 reverse=0 zone=none", &error));
    EXPECT_NE(error.find("steer"), std::string::npos) << error;
    EXPECT_FALSE(deserialize("tick=1 steer=0 throttle=0 brake=0 reverse=2 zone=none", &error));
    EXPECT_FALSE(deserialize("tick=1 steer=0 throttle=0 brake=0 reverse=0 zone=sideways", &error));
    EXPECT_FALSE(deserialize("tick=1 wings=0 throttle=0 brake=0 reverse=0 zone=none", &error));
    EXPECT_NE(error.find("unknown key 'wings'"), std::string::npos) << error;
    EXPECT_FALSE(deserialize("garbage", &error));
}

// Issue 11 (found by reading what tests/fuzz/controls_text feeds it): from_chars accepts "nan" and
// "inf", and six fields with one repeated passed the count while leaving another field unset.
TEST(Controls, DeserializeRejectsNonFiniteAndRepeatedFields) {
    std::string error;
    EXPECT_FALSE(deserialize("tick=1 steer=nan throttle=0 brake=0 reverse=0 zone=none", &error));
    EXPECT_EQ(error, "bad value for 'steer': 'nan'");
    EXPECT_FALSE(deserialize("tick=1 steer=0 throttle=inf brake=0 reverse=0 zone=none", &error));
    EXPECT_EQ(error, "bad value for 'throttle': 'inf'");
    EXPECT_FALSE(deserialize("tick=1 steer=0 throttle=0 brake=1e39 reverse=0 zone=none", &error));
    EXPECT_FALSE(deserialize("tick=1 steer=0.5 steer=-0.5 brake=0 reverse=0 zone=none", &error));
    EXPECT_EQ(error, "key 'steer' appears twice (expected each of tick steer throttle brake reverse zone once)");
}

TEST(Controls, ResetRestoresDefaults) {
    Controls c;
    c.steer = 0.5f;
    c.zone = PedalZone::Brake;
    c.reset();
    EXPECT_EQ(c, Controls{});
}

}  // namespace
}  // namespace hd
