#include "render/Hud.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(Hud, LapTimeFormat) {
    EXPECT_EQ(formatLapTime(0.0), "0:00.000");
    EXPECT_EQ(formatLapTime(83.4567), "1:23.457");
    EXPECT_EQ(formatLapTime(600.0), "10:00.000");
    EXPECT_EQ(formatLapTime(-1.0), "--:--.---");
    EXPECT_EQ(formatLapTime(NAN), "--:--.---");
}

TEST(Hud, DisplayedZoneFromDirectInput) {
    Controls c;
    EXPECT_EQ(displayedZone(c), PedalZone::Neutral);
    c.throttle = 1.0f;
    EXPECT_EQ(displayedZone(c), PedalZone::Forward);
    c.reverse = true;
    EXPECT_EQ(displayedZone(c), PedalZone::Reverse);
    c.brake = 1.0f;
    EXPECT_EQ(displayedZone(c), PedalZone::Brake);
    c.zone = PedalZone::Neutral;  // a gesture zone wins
    EXPECT_EQ(displayedZone(c), PedalZone::Neutral);
}

}  // namespace
}  // namespace hd
