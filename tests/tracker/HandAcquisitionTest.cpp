// HandAcquisition: which end of a forearm blob is the hand when the forearm is raised or hangs, which blob
// makes a bare arm's hand, and the palm at the far end of a tracked hand's arm.

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tracker/HandAcquisition.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerSettings.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

// A face of radius 40 at (320, 150) in 640x480: its shoulders' line at y = 150 + 1.9 * 40 = 226.
FaceTrack face() {
    FaceTrack f;
    f.active = true;
    f.state = TrackState::Tracking;
    f.pos = {320, 150};
    f.r = 40;
    return f;
}

constexpr float kHandR = 20.0f;
constexpr float kMargin = 13.0f;  // two cells of a 96-cell reduction of 640 pixels
const cv::Size kFrame(640, 480);

// The candidates of `img` for the face above, a new hand of kHandR, the skin prior, no tracked hands
// and nothing static.
std::vector<HandCandidate> candidatesOf(const cv::Mat& img, const std::array<UpperArm, 2>& arms,
                                        const TrackerTuning& tuning) {
    const SkinModel model;
    const StaticBackground statics(tuning);
    return findHandCandidates(img, face(), HandPair{}, model, skinLevel(TrackerSettings{}.skinThreshold), false, kHandR,
                              arms, statics, tuning);
}

TEST(HandAcquisition, ARaisedForearmsHandIsItsUpperEnd) {
    const TrackerTuning tuning;
    // A hand beside the face (fingertips at y 140), the elbow at chest height (y 300).
    EXPECT_TRUE(isRaisedForearm({220, 140}, {200, 300}, face(), kHandR, kFrame, kMargin, tuning));
    // Tilted by 40 degrees from the vertical: still raised.
    EXPECT_TRUE(isRaisedForearm({470, 150}, {380, 257}, face(), kHandR, kFrame, kMargin, tuning));
}

TEST(HandAcquisition, AForearmNotRaisedKeepsTheLapRule) {
    const TrackerTuning tuning;
    // The upper end at the shoulders (a hanging arm's top, or a forearm resting on the wheel).
    EXPECT_FALSE(isRaisedForearm({220, 220}, {200, 400}, face(), kHandR, kFrame, kMargin, tuning));
    // Lying across the picture (wider than tall): a shelf, or a forearm across the chest.
    EXPECT_FALSE(isRaisedForearm({100, 150}, {260, 250}, face(), kHandR, kFrame, kMargin, tuning));
    // Too short for a forearm (a hand alone): either end gives the same palm.
    EXPECT_FALSE(isRaisedForearm({220, 150}, {215, 200}, face(), kHandR, kFrame, kMargin, tuning));
    // The lower end at the face's height: a patch beside the head, not an elbow.
    EXPECT_FALSE(isRaisedForearm({420, 40}, {440, 170}, face(), kHandR, kFrame, kMargin, tuning));
}

TEST(HandAcquisition, APatchCutByTheFrameIsNoRaisedForearm) {
    const TrackerTuning tuning;
    // Skin-coloured wall running off the frame's top, its side, or its bottom.
    EXPECT_FALSE(isRaisedForearm({200, 5}, {190, 300}, face(), kHandR, kFrame, kMargin, tuning));
    EXPECT_FALSE(isRaisedForearm({3, 120}, {40, 300}, face(), kHandR, kFrame, kMargin, tuning));
    EXPECT_FALSE(isRaisedForearm({150, 100}, {120, 478}, face(), kHandR, kFrame, kMargin, tuning));
}

// The real tuning set's hagrid_rock_18e20af8: a person standing, the left arm hanging at the side
// below a short sleeve. The elbow (an upper arm of 2.45 face radii below the shoulder at
// (388, 226)) is at about (408, 322).
TEST(HandAcquisition, AnArmHangingFromItsElbowHasItsHandBelow) {
    const TrackerTuning tuning;
    const cv::Point2f elbow(408, 322);
    EXPECT_TRUE(isHangingArm({405, 330}, {415, 460}, elbow, face(), kHandR, kFrame, kMargin, tuning));
}

TEST(HandAcquisition, WhatOnlyLooksLikeAHangingArmKeepsTheLapRule) {
    const TrackerTuning tuning;
    const cv::Point2f elbow(408, 322);
    // Slanted by more than about 18 degrees: a forearm reaching down and across to the lap.
    EXPECT_FALSE(isHangingArm({405, 330}, {365, 440}, elbow, face(), kHandR, kFrame, kMargin, tuning));
    // Too short for an arm (a hand alone at the elbow): either end gives the same palm.
    EXPECT_FALSE(isHangingArm({405, 330}, {407, 380}, elbow, face(), kHandR, kFrame, kMargin, tuning));
    // The upper end more than a face radius from the elbow: a forearm held up, its hand on top.
    EXPECT_FALSE(isHangingArm({405, 250}, {410, 400}, elbow, face(), kHandR, kFrame, kMargin, tuning));
    // Run to the frame's bottom (the real tuning set's hagrid_none_0a272153: a hand at the side
    // joined to the skin-coloured floor below it): the lower end may be no hand.
    EXPECT_FALSE(isHangingArm({405, 330}, {415, 475}, elbow, face(), kHandR, kFrame, kMargin, tuning));
}

// Both upper arms sleeved (not bare: their elbows only place the forearms) and seen, the left
// elbow at about (408, 322): an upper arm of 2.45 face radii below its shoulder at (388, 226).
std::array<UpperArm, 2> sleevedUpperArms(const TrackerTuning& tuning) {
    std::array<UpperArm, 2> arms;
    for (int h = 0; h < 2; ++h) {
        arms[static_cast<std::size_t>(h)].shoulder = shoulderOf(face(), h, false, tuning);
        arms[static_cast<std::size_t>(h)].radius = 12;
        arms[static_cast<std::size_t>(h)].seen = true;
    }
    arms[0].elbow = {232, 322};
    arms[1].elbow = {408, 322};
    return arms;
}

// Through findHandCandidates: a sleeved upper arm (not bare: its elbow only places the forearm),
// the bare forearm and hand hanging straight down from it. The lap (y 350) is nearer the elbow end
// than the hand at y 450.
TEST(HandAcquisition, AHangingArmsCandidateIsAtItsLowerEnd) {
    const TrackerTuning tuning;
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    std::array<UpperArm, 2> arms = sleevedUpperArms(tuning);
    cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
    cv::line(img, cv::Point(410, 330), cv::Point(414, 440), skin, 24);
    const cv::Point2f hand(414, 440);
    cv::circle(img, cv::Point(hand), static_cast<int>(kHandR), skin, cv::FILLED);
    const std::vector<HandCandidate> cands = candidatesOf(img, arms, tuning);
    ASSERT_EQ(cands.size(), 1u);
    EXPECT_LT(std::hypot(cands[0].palm.x - hand.x, cands[0].palm.y - hand.y), kHandR)
        << "palm at " << cands[0].palm.x << ", " << cands[0].palm.y;
    // Without the elbow seen, the lap rule takes the upper end.
    arms[1].seen = false;
    const std::vector<HandCandidate> lap = candidatesOf(img, arms, tuning);
    ASSERT_EQ(lap.size(), 1u);
    EXPECT_LT(lap[0].palm.y, 360.0f);
}

// The real tuning set's hagrid_rock_18e20af8 again: a watch band cuts the hand off its hanging arm,
// and the hand is a blob of its own just below the arm's end. Both blobs then give the hand.
TEST(HandAcquisition, AHandCutOffItsHangingArmIsBelowTheGap) {
    const TrackerTuning tuning;
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    const std::array<UpperArm, 2> arms = sleevedUpperArms(tuning);
    cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
    cv::line(img, cv::Point(410, 330), cv::Point(412, 400), skin, 24);  // ends at y 412
    const cv::Point2f hand(414, 450);                                   // from y 430: an 18 px gap
    cv::circle(img, cv::Point(hand), static_cast<int>(kHandR), skin, cv::FILLED);
    const std::vector<HandCandidate> cands = candidatesOf(img, arms, tuning);
    ASSERT_EQ(cands.size(), 2u);
    for (const HandCandidate& c : cands)
        EXPECT_LT(std::hypot(c.palm.x - hand.x, c.palm.y - hand.y), kHandR)
            << "palm at " << c.palm.x << ", " << c.palm.y;
}

// A hand resting against a skin-coloured patch of the room (a door, a wall) is one blob with it.
// The blob is far larger than any arm, so its hand is where it comes nearest the lap (face + 5 face
// radii: (320, 350)), not an end of its axis (the patch's top or bottom, in the room).
TEST(HandAcquisition, AHandTouchingARoomSizedBlobIsWhereTheBlobMeetsTheBody) {
    const TrackerTuning tuning;
    cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    cv::rectangle(img, cv::Rect(450, 150, 190, 330), skin, cv::FILLED);
    const cv::Point2f hand(440, 350);
    cv::circle(img, cv::Point(hand), static_cast<int>(kHandR), skin, cv::FILLED);
    const std::vector<HandCandidate> cands = candidatesOf(img, {}, tuning);
    ASSERT_FALSE(cands.empty());
    bool atTheHand = false;
    for (const HandCandidate& c : cands) atTheHand = atTheHand || std::hypot(c.palm.x - hand.x, c.palm.y - hand.y) < kHandR;
    EXPECT_TRUE(atTheHand) << "first candidate at " << cands.front().palm.x << ", " << cands.front().palm.y;
}

// A bare right forearm hanging from its elbow: where it ends inside the frame its hand is there;
// where it runs to the frame's side it goes on beyond the frame (the real tuning set's
// hagrid_call_1f5fb137: a bare elbow cut by the frame's edge was taken as the hand) and the blob
// makes no hand for that arm.
TEST(HandAcquisition, AnArmCutByTheFramesSideMakesNoHand) {
    const TrackerTuning tuning;
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    std::array<UpperArm, 2> arms;
    arms[0].shoulder = shoulderOf(face(), 0, false, tuning);
    arms[0].elbow = {200, 330};
    arms[0].radius = 12;
    arms[0].bare = arms[0].seen = true;
    const auto rightHands = [&](float endX) {
        cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
        cv::line(img, cv::Point(arms[0].shoulder), cv::Point(arms[0].elbow), skin, 24);
        cv::line(img, cv::Point(arms[0].elbow), cv::Point(static_cast<int>(endX), 330), skin, 24);
        cv::circle(img, cv::Point(static_cast<int>(endX), 330), static_cast<int>(kHandR), skin, cv::FILLED);
        std::vector<cv::Point2f> palms;
        for (const HandCandidate& c : candidatesOf(img, arms, tuning))
            if (c.hand == 0) palms.push_back(c.palm);
        return palms;
    };
    const std::vector<cv::Point2f> inside = rightHands(90.0f);
    ASSERT_EQ(inside.size(), 1u);
    EXPECT_LT(std::hypot(inside[0].x - 90.0f, inside[0].y - 330.0f), kHandR);
    EXPECT_TRUE(rightHands(-5.0f).empty());
}

// Tuning set skin-none-s4, hands_on_arms at 320x240, with the face centred on the face: the bare
// right arm ran into a skin-coloured patch of the room, and that blob's far end (a corner of the
// frame, 103 px from the elbow) fitted an arm's reach and beat the forearm with its hand (18 px).
TEST(HandAcquisition, AnArmSizedBlobMakesABetterHandThanTheRoom) {
    const float maxArmPx = 135.0f;
    HandCandidate forearm;
    forearm.armLengthPx = 18.0f;
    HandCandidate room = forearm;
    room.armLengthPx = 103.0f;
    room.roomSized = true;
    EXPECT_TRUE(betterArmCandidate(forearm, room, maxArmPx));
    EXPECT_FALSE(betterArmCandidate(room, forearm, maxArmPx));
    // Of two arm-sized blobs, one within reach, and of two within reach, the longer.
    HandCandidate longer = forearm;
    longer.armLengthPx = 60.0f;
    HandCandidate tooLong = forearm;
    tooLong.armLengthPx = 200.0f;
    EXPECT_TRUE(betterArmCandidate(longer, forearm, maxArmPx));
    EXPECT_TRUE(betterArmCandidate(forearm, tooLong, maxArmPx));
    EXPECT_FALSE(betterArmCandidate(forearm, forearm, maxArmPx));
}

// The skin nothing explains, over a part of the frame (the arm-end check asks for one arm's
// surroundings each frame): the same cells as the whole reduced frame's, cropped.
TEST(UnexplainedSkin, APartIsACropOfTheWhole) {
    const TrackerTuning tuning;
    cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    cv::line(img, {150, 420}, {230, 330}, skin, 30);
    cv::circle(img, {240, 320}, static_cast<int>(kHandR), skin, cv::FILLED);
    cv::circle(img, {455, 300}, 17, skin, cv::FILLED);
    const SkinModel model;
    const StaticBackground statics(tuning);
    HandPair hands;
    hands[1].active = true;
    hands[1].pos = {455, 300};
    hands[1].r = kHandR;
    const int level = skinLevel(TrackerSettings{}.skinThreshold);
    const UnexplainedSkin whole = unexplainedSkin(img, face(), hands, model, level, kHandR, {}, statics, tuning);
    ASSERT_EQ(whole.cells, cv::Rect({0, 0}, whole.gridSize));
    // The left hand is explained: masked.
    EXPECT_EQ(whole.mask.at<std::uint8_t>(static_cast<int>(300 / whole.sy), static_cast<int>(455 / whole.sx)), 0);
    EXPECT_EQ(whole.mask.at<std::uint8_t>(static_cast<int>(320 / whole.sy), static_cast<int>(240 / whole.sx)), 255);
    const UnexplainedSkin part = unexplainedSkin(img, face(), hands, model, level, kHandR, {}, statics, tuning, -1,
                                                 cv::Rect(100, 250, 200, 200));
    ASSERT_FALSE(part.cells.empty());
    EXPECT_EQ(part.gridSize, whole.gridSize);
    // Inside by a cell: the opening (an erosion first) sees past the part's edge only in the whole.
    const cv::Rect inner(part.cells.x + 1, part.cells.y + 1, part.cells.width - 2, part.cells.height - 2);
    const cv::Rect innerInPart(1, 1, inner.width, inner.height);
    EXPECT_EQ(cv::norm(part.mask(innerInPart), whole.mask(inner), cv::NORM_INF), 0.0);
    // Keeping the left hand in leaves its skin.
    const UnexplainedSkin kept = unexplainedSkin(img, face(), hands, model, level, kHandR, {}, statics, tuning, 1);
    EXPECT_EQ(kept.mask.at<std::uint8_t>(static_cast<int>(300 / kept.sy), static_cast<int>(455 / kept.sx)), 255);
}

// The unexplained skin of a 640x480 frame (96 x 72 cells): a bare forearm, 3 cells wide, from
// `elbow` to a hand's disk at `hand`; `cells`: the part of the grid it covers.
UnexplainedSkin armMask(cv::Point elbow, cv::Point hand, cv::Rect cells = cv::Rect(0, 0, 96, 72)) {
    UnexplainedSkin s;
    s.gridSize = {96, 72};
    s.sx = s.sy = 640.0f / 96.0f;
    cv::Mat whole = cv::Mat::zeros(s.gridSize, CV_8UC1);
    const auto cell = [&](cv::Point p) {
        return cv::Point(cvRound(static_cast<float>(p.x) / s.sx), cvRound(static_cast<float>(p.y) / s.sy));
    };
    cv::line(whole, cell(elbow), cell(hand), 255, 3);
    cv::circle(whole, cell(hand), cvRound(kHandR / s.sx), 255, cv::FILLED);
    s.cells = cells;
    s.mask = whole(cells).clone();
    return s;
}

// A forearm hanging from the elbow at (200, 300) runs down and right to its hand; the tracked
// estimate lags at the wrist. The palm is one R1 in from the arm's far end.
TEST(PalmAtArmEnd, IsOneHandRadiusInFromTheFarEndOfTheArm) {
    const TrackerTuning tuning;
    const cv::Point elbow(200, 300), hand(330, 380);
    const UnexplainedSkin s = armMask(elbow, hand);
    const cv::Point2f wrist(260, 337);
    const auto palm = palmAtArmEnd(s, wrist, kHandR, cv::Point2f(elbow), tuning.maxArmBlobDisks, face(), tuning);
    ASSERT_TRUE(palm.has_value());
    // On the hand's disk (one R1 in from the end farthest along the blob, which lies on the
    // disk's edge, not always straight ahead), well beyond the wrist.
    EXPECT_LT(std::hypot(palm->x - static_cast<float>(hand.x), palm->y - static_cast<float>(hand.y)), kHandR)
        << palm->x << ", " << palm->y;
    EXPECT_GT(std::hypot(palm->x - wrist.x, palm->y - wrist.y), 3.0f * kHandR);
    // The same over a part of the frame that holds the arm.
    const UnexplainedSkin part = armMask(elbow, hand, cv::Rect(20, 35, 40, 30));
    const auto inPart = palmAtArmEnd(part, wrist, kHandR, cv::Point2f(elbow), tuning.maxArmBlobDisks, face(), tuning);
    ASSERT_TRUE(inPart.has_value());
    EXPECT_LT(std::hypot(inPart->x - palm->x, inPart->y - palm->y), 0.5f);
}

TEST(PalmAtArmEnd, NoneWhereTheBlobIsNoArmOfThatElbow) {
    const TrackerTuning tuning;
    const cv::Point elbow(200, 300), hand(330, 380);
    const cv::Point2f wrist(260, 337);
    const float disks = tuning.maxArmBlobDisks;
    // No skin under the estimate.
    EXPECT_FALSE(palmAtArmEnd(armMask(elbow, hand), {500, 100}, kHandR, cv::Point2f(elbow), disks, face(), tuning));
    // The blob starts farther than armFromElbowFaceR face radii from the elbow asked about.
    EXPECT_FALSE(palmAtArmEnd(armMask(elbow, hand), wrist, kHandR, {120, 200}, disks, face(), tuning));
    // Larger than `maxBlobDisks` hand disks.
    EXPECT_FALSE(palmAtArmEnd(armMask(elbow, hand), wrist, kHandR, cv::Point2f(elbow), 1.0f, face(), tuning));
    // Cut by the edge of the part (it runs on beyond): not one arm. Cut by the frame's edge: fine.
    EXPECT_FALSE(palmAtArmEnd(armMask(elbow, hand, cv::Rect(20, 35, 25, 30)), wrist, kHandR, cv::Point2f(elbow), disks,
                              face(), tuning));
    EXPECT_TRUE(palmAtArmEnd(armMask(elbow, {330, 470}, cv::Rect(20, 35, 40, 37)), wrist, kHandR, cv::Point2f(elbow),
                             disks, face(), tuning));
}

}  // namespace
}  // namespace hd
