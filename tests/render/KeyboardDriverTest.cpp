#include "input/KeyboardDriver.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hd {
namespace {

Controls hold(KeyboardDriver& k, DriveKeys keys, float seconds, float speed, float dt = 1.0f / 60.0f) {
    Controls c;
    for (float t = 0.0f; t < seconds - 1e-6f; t += dt) c = k.update(keys, dt, speed);
    return c;
}

TEST(KeyboardDriver, SteerRampsInRatherThanJumping) {
    KeyboardDriver k;
    DriveKeys right;
    right.right = true;
    const Controls first = k.update(right, 1.0f / 60.0f, 0.0f);
    EXPECT_GT(first.steer, 0.0f);
    EXPECT_LT(first.steer, 0.1f);
    const Controls later = hold(k, right, 1.0f, 0.0f);
    EXPECT_FLOAT_EQ(later.steer, 1.0f);  // full lock at standstill after a second
}

TEST(KeyboardDriver, ReturnsToCentreWhenReleased) {
    KeyboardDriver k;
    DriveKeys left;
    left.left = true;
    hold(k, left, 1.0f, 0.0f);
    EXPECT_FLOAT_EQ(k.steer(), -1.0f);
    const Controls released = hold(k, DriveKeys{}, 0.5f, 0.0f);
    EXPECT_FLOAT_EQ(released.steer, 0.0f);
}

TEST(KeyboardDriver, HighSpeedReducesLockAndRate) {
    KeyboardDriver k;
    EXPECT_FLOAT_EQ(k.lockAt(0.0f), 1.0f);
    EXPECT_NEAR(k.lockAt(40.0f), KeyboardSettings{}.highSpeedLock, 1e-6f);
    EXPECT_LT(k.rateAt(30.0f), k.rateAt(0.0f));
    DriveKeys right;
    right.right = true;
    const Controls fast = hold(k, right, 2.0f, 35.0f);
    EXPECT_NEAR(fast.steer, KeyboardSettings{}.highSpeedLock, 1e-5f);
    // Lock shrinks monotonically with speed.
    float prev = 2.0f;
    for (float v = 0.0f; v <= 40.0f; v += 2.0f) {
        EXPECT_LE(k.lockAt(v), prev);
        prev = k.lockAt(v);
    }
}

TEST(KeyboardDriver, CounterSteerPassesCentreQuickly) {
    KeyboardDriver a, b;
    DriveKeys left, right;
    left.left = true;
    right.right = true;
    hold(a, left, 1.0f, 0.0f);
    // From full left, pressing right reaches centre faster than ramping up from centre to full.
    int ticksToCentre = 0;
    while (a.update(right, 1.0f / 60.0f, 0.0f).steer < 0.0f) ++ticksToCentre;
    int ticksToLock = 0;
    while (b.update(right, 1.0f / 60.0f, 0.0f).steer < 1.0f) ++ticksToLock;
    EXPECT_LT(ticksToCentre, ticksToLock);
}

TEST(KeyboardDriver, PedalsAndReverseLatch) {
    KeyboardDriver k;
    DriveKeys up;
    up.throttle = true;
    Controls c = k.update(up, 0.016f, 0.0f);
    EXPECT_EQ(c.throttle, 1.0f);
    EXPECT_EQ(c.brake, 0.0f);
    EXPECT_FALSE(c.reverse);
    DriveKeys down;
    down.back = true;
    c = k.update(down, 0.016f, 10.0f);  // moving forwards: "back" brakes
    EXPECT_EQ(c.brake, 1.0f);
    EXPECT_FALSE(c.reverse);
    c = k.update(down, 0.016f, 0.1f);   // nearly stopped: "back" selects reverse and drives
    EXPECT_TRUE(c.reverse);
    EXPECT_EQ(c.throttle, 1.0f);
    DriveKeys space;
    space.handbrake = true;
    space.throttle = true;
    c = k.update(space, 0.016f, 5.0f);
    EXPECT_EQ(c.brake, 1.0f);
    EXPECT_EQ(c.throttle, 0.0f);
}

TEST(KeyboardDriver, NonFiniteInputsAreHarmless) {
    KeyboardDriver k;
    DriveKeys right;
    right.right = true;
    const Controls c = k.update(right, NAN, INFINITY);
    EXPECT_TRUE(isValid(c));
    EXPECT_EQ(c.steer, 0.0f);
    const Controls d = k.update(right, 100.0f, 0.0f);  // a huge dt is clamped, not a jump to lock
    EXPECT_LE(d.steer, 1.0f);
    EXPECT_TRUE(isValid(d));
}

}  // namespace
}  // namespace hd
