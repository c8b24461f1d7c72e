// HandMotion: the corners found on a crop about the hand are the corners of the whole patch, and
// the motion of a textured hand patch is its shift.
#include "tracker/HandMotion.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

// Blurred noise: corners of every strength, as on a hand's outline, knuckles and creases.
cv::Mat texture(cv::Size size, int seed, int type = CV_8UC1) {
    cv::Mat m(size, type);
    cv::RNG rng(static_cast<std::uint64_t>(seed));
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(m, m, cv::Size(0, 0), 1.5);
    return m;
}

TEST(HandMotion, CornersOnTheCropAreTheCornersOfTheWholePatch) {
    const TrackerTuning tuning;
    int compared = 0, corners = 0;
    for (const int side : {48, 47, 24})
        for (int seed = 1; seed <= 6; ++seed) {
            const cv::Mat luma = texture(cv::Size(side, side), seed);
            for (const int radius : {2, 5, 12, 19, 30}) {  // 30: the crop is the whole patch
                cv::Mat mask = cv::Mat::zeros(luma.size(), CV_8UC1);
                cv::circle(mask, cv::Point(side / 2, side / 2), radius, 255, cv::FILLED);
                std::vector<cv::Point2f> want;
                cv::goodFeaturesToTrack(luma, want, tuning.motionMaxCorners, tuning.motionCornerQuality,
                                        tuning.motionCornerMinDistanceCells, mask);
                const std::vector<cv::Point2f> got = handCorners(luma, radius, tuning);
                ASSERT_EQ(got.size(), want.size()) << side << " " << seed << " " << radius;
                for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got[i], want[i]) << i;
                ++compared;
                corners += static_cast<int>(want.size());
            }
        }
    EXPECT_EQ(compared, 90);
    EXPECT_GT(corners, 90 * 4);  // the textures do have corners to compare
}

TEST(HandMotion, ATexturedHandMovedIsFollowed) {
    const TrackerTuning tuning;
    const cv::Mat scene = texture(cv::Size(400, 300), 7, CV_8UC3);
    HandTrack hand, other;
    hand.active = other.active = true;
    hand.pos = {200, 150};
    hand.r = 20;
    other.rings = {{210, 160, 12}};  // the hand lies on the other forearm: its patch is kept
    const cv::Mat before = scene(cv::Rect(50, 50, 320, 240)).clone();
    keepMotionPatch(before, hand, other, tuning);
    ASSERT_FALSE(hand.motionLuma.empty());
    // The scene under the fixed frame moves by (-3, 2) pixels: the hand moved by (3, -2).
    const cv::Mat after = scene(cv::Rect(47, 52, 320, 240)).clone();
    const auto moved = handMotion(after, hand, tuning);
    ASSERT_TRUE(moved.has_value());
    EXPECT_NEAR(moved->x, 3.0f, 0.6f);
    EXPECT_NEAR(moved->y, -2.0f, 0.6f);
    const auto still = handMotion(before, hand, tuning);
    ASSERT_TRUE(still.has_value());
    EXPECT_NEAR(still->x, 0.0f, 0.2f);
    EXPECT_NEAR(still->y, 0.0f, 0.2f);
}

TEST(HandMotion, NoPatchOrNoCornersGiveNoMotion) {
    const TrackerTuning tuning;
    HandTrack hand, other;
    hand.active = other.active = true;
    hand.pos = {160, 120};
    hand.r = 15;
    const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(90, 120, 160));
    // Away from the other forearm no patch is kept, and nothing is measured.
    other.rings = {{20, 20, 10}};
    keepMotionPatch(flat, hand, other, tuning);
    EXPECT_TRUE(hand.motionLuma.empty());
    EXPECT_FALSE(handMotion(flat, hand, tuning).has_value());
    // On it, a patch without a corner gives no motion rather than a guess.
    other.rings = {{165, 125, 10}};
    keepMotionPatch(flat, hand, other, tuning);
    ASSERT_FALSE(hand.motionLuma.empty());
    EXPECT_FALSE(handMotion(flat, hand, tuning).has_value());
    // At the frame's edge no patch is kept.
    hand.pos = {5, 120};
    other.rings = {{8, 120, 10}};
    keepMotionPatch(flat, hand, other, tuning);
    EXPECT_TRUE(hand.motionLuma.empty());
}

}  // namespace
}  // namespace hd
