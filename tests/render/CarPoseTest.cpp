#include "render/CarPose.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(CarPose, InterpolatesBetweenTicks) {
    CarState a, b;
    a.position = {0.0f, 0.5f, 0.0f};
    b.position = {0.0f, 0.5f, 1.0f};
    a.yawRad = 3.1f;
    b.yawRad = -3.1f;  // across the +-pi seam
    a.wheels[0].spinRad = 0.0f;
    b.wheels[0].spinRad = 1.0f;
    a.tick = 1;
    b.tick = 2;
    const CarState m = interpolate(a, b, 0.25f);
    EXPECT_FLOAT_EQ(m.position.z, 0.25f);
    EXPECT_FLOAT_EQ(m.wheels[0].spinRad, 0.25f);
    EXPECT_EQ(m.tick, 2u);
    EXPECT_NEAR(std::fabs(m.yawRad), 3.1f + 0.25f * (6.2831853f - 6.2f), 1e-3f);  // short way round
    EXPECT_EQ(interpolate(a, b, 7.0f).position, b.position);   // clamped
    EXPECT_EQ(interpolate(a, b, -1.0f).position, a.position);
    EXPECT_EQ(interpolate(a, b, NAN).position, b.position);
}

TEST(CarPose, SteeringWheelTurnsWithInput) {
    EXPECT_EQ(steeringWheelAngle(0.0f), 0.0f);
    EXPECT_NEAR(steeringWheelAngle(1.0f), 2.4f, 1e-6f);
    EXPECT_NEAR(steeringWheelAngle(-5.0f), -2.4f, 1e-6f);
    EXPECT_EQ(steeringWheelAngle(NAN), 0.0f);
}

}  // namespace
}  // namespace hd
