// FrameClock: nominal frames from timestamps. At 30 fps every frame is exactly one step (this is
// what keeps the tracker's figures to the digit at its nominal rate), at 15 fps two.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "tracker/FrameClock.h"

namespace hd {
namespace {

TEST(FrameClock, ThirtyFpsTimestampsAreOneStepEach) {
    FrameClock clock(30.0);
    for (std::int64_t k = 0; k < 100000; ++k) {
        ASSERT_EQ(clock.advance(static_cast<double>(k) / 30.0), 1) << k;
        ASSERT_EQ(clock.now(), k + 1);
    }
}

TEST(FrameClock, FifteenFpsIsTwoStepsAndADroppedFrameCounts) {
    FrameClock clock(30.0);
    EXPECT_EQ(clock.advance(0.0), 1);  // the first frame
    EXPECT_EQ(clock.advance(2.0 / 30.0), 2);
    EXPECT_EQ(clock.advance(4.0 / 30.0), 2);
    EXPECT_EQ(clock.advance(5.0 / 30.0), 1);
    EXPECT_EQ(clock.advance(8.0 / 30.0), 3);  // two frames dropped
    EXPECT_EQ(clock.now(), 9);
    EXPECT_EQ(clock.step(), 3);
}

TEST(FrameClock, NoUsableTimestampIsOneStep) {
    FrameClock clock(30.0);
    EXPECT_EQ(clock.advance(std::numeric_limits<double>::quiet_NaN()), 1);
    EXPECT_EQ(clock.advance(1.0), 1);               // first finite timestamp
    EXPECT_EQ(clock.advance(1.0), 1);               // time did not advance
    EXPECT_EQ(clock.advance(0.5), 1);               // went back (a clip restarted)
    EXPECT_EQ(clock.advance(0.5 + 1.0 / 30.0), 1);  // and goes on from there
    EXPECT_EQ(clock.advance(std::numeric_limits<double>::infinity()), 1);
    EXPECT_EQ(clock.advance(0.5 + 3.0 / 30.0), 2);  // the infinite one was not kept
    EXPECT_EQ(clock.advance(0.5 + 3.2 / 30.0), 1);  // under half a frame still counts as one
    EXPECT_EQ(clock.advance(1.0e9), FrameClock::kMaxStep);
}

TEST(FrameClock, ReachedIsModuloAtOneStepAndCatchesPassedMultiples) {
    FrameClock clock(30.0);
    for (std::int64_t k = 0; k < 50; ++k) {
        clock.advance(static_cast<double>(k) / 30.0);
        EXPECT_EQ(clock.reached(10), clock.now() % 10 == 0) << k;
        EXPECT_TRUE(clock.reached(1));
        EXPECT_TRUE(clock.reached(0));  // counts as 1
    }
    FrameClock slow(30.0);
    int reached = 0;
    for (std::int64_t k = 0; k < 60; k += 3) {  // 10 fps: now() = 1, 4, 7, ..., 58
        slow.advance(static_cast<double>(k) / 30.0);
        reached += slow.reached(10);
    }
    EXPECT_EQ(reached, 5);  // 10, 20, 30, 40, 50 were each passed once
}

TEST(FrameClock, ResetStartsAgain) {
    FrameClock clock(30.0);
    clock.advance(0.0);
    clock.advance(1.0);
    clock.reset();
    EXPECT_EQ(clock.now(), 0);
    EXPECT_EQ(clock.advance(5.0), 1);
    EXPECT_EQ(clock.now(), 1);
}

}  // namespace
}  // namespace hd
