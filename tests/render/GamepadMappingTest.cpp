#include "input/GamepadMapping.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(GamepadMapping, DeadZoneIsZeroAndEdgesReachOne) {
    EXPECT_EQ(applyDeadZone(0.1f, 0.12f), 0.0f);
    EXPECT_EQ(applyDeadZone(-0.12f, 0.12f), 0.0f);
    EXPECT_FLOAT_EQ(applyDeadZone(1.0f, 0.12f), 1.0f);
    EXPECT_FLOAT_EQ(applyDeadZone(-1.0f, 0.12f), -1.0f);
    EXPECT_NEAR(applyDeadZone(0.56f, 0.12f), 0.5f, 1e-6f);  // rescaled, continuous past the dead zone
    EXPECT_EQ(applyDeadZone(NAN, 0.1f), 0.0f);
    EXPECT_FLOAT_EQ(applyDeadZone(3.0f, 0.1f), 1.0f);
}

TEST(GamepadMapping, TriggersMapFromGlfwRange) {
    GamepadReading r;  // triggers released = -1
    Controls c = mapGamepad(r);
    EXPECT_EQ(c.throttle, 0.0f);
    EXPECT_EQ(c.brake, 0.0f);
    r.rightTrigger = 1.0f;
    r.leftTrigger = 0.0f;  // half travel
    c = mapGamepad(r);
    EXPECT_FLOAT_EQ(c.throttle, 1.0f);
    EXPECT_NEAR(c.brake, (0.5f - 0.05f) / 0.95f, 1e-6f);
}

TEST(GamepadMapping, SteerKeepsSignAndIsFinerNearCentre) {
    GamepadReading r;
    r.leftX = -1.0f;
    EXPECT_FLOAT_EQ(mapGamepad(r).steer, -1.0f);
    r.leftX = 0.5f;
    const float s = mapGamepad(r).steer;
    EXPECT_GT(s, 0.0f);
    EXPECT_LT(s, applyDeadZone(0.5f, GamepadSettings{}.stickDeadZone));
    r.leftX = NAN;
    EXPECT_EQ(mapGamepad(r).steer, 0.0f);
}

TEST(GamepadMapping, ButtonsBrakeAndReverse) {
    GamepadReading r;
    r.rightTrigger = 1.0f;
    r.brakeButton = true;
    r.reverseButton = true;
    const Controls c = mapGamepad(r);
    EXPECT_EQ(c.brake, 1.0f);
    EXPECT_EQ(c.throttle, 0.0f);
    EXPECT_TRUE(c.reverse);
}

}  // namespace
}  // namespace hd
