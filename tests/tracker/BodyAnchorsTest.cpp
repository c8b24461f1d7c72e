// BodyAnchors: shoulders from the face, far ends along a blob, the upper arm and when it is bare.

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tracker/BodyAnchors.h"
#include "tracker/ChainModel.h"
#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

FaceTrack faceAt(cv::Point2f pos, float r) {
    FaceTrack f;
    f.active = true;
    f.state = TrackState::Tracking;
    f.pos = pos;
    f.r = r;
    return f;
}

TEST(BodyAnchors, ShouldersBelowTheFaceOnEachSide) {
    const TrackerTuning tune;
    const FaceTrack face = faceAt({100, 50}, 20);
    const cv::Point2f right = shoulderOf(face, 0, false, tune), left = shoulderOf(face, 1, false, tune);
    // Unmirrored, the person's right shoulder is on the image's left.
    EXPECT_FLOAT_EQ(right.x, 100 - tune.shoulderSidewaysFaceR * 20);
    EXPECT_FLOAT_EQ(left.x, 100 + tune.shoulderSidewaysFaceR * 20);
    EXPECT_FLOAT_EQ(right.y, 50 + tune.shoulderBelowFaceR * 20);
    EXPECT_FLOAT_EQ(left.y, right.y);
    // A mirrored camera swaps the sides; the head's roll does not move the shoulders.
    EXPECT_FLOAT_EQ(shoulderOf(face, 0, true, tune).x, left.x);
    FaceTrack rolled = face;
    rolled.roll = 20;
    EXPECT_FLOAT_EQ(shoulderOf(rolled, 0, false, tune).x, right.x);
}

// An L: down from the source, then sideways. Its far end is the foot's tip, the length the
// path along the blob (not the straight line).
TEST(BodyAnchors, FarEndAlongAnL) {
    cv::Mat blob(24, 20, CV_8UC1, cv::Scalar(0));
    blob(cv::Rect(5, 0, 1, 21)).setTo(255);   // x = 5, y 0..20
    blob(cv::Rect(5, 20, 11, 1)).setTo(255);  // y = 20, x 5..15
    const std::vector<BlobFarEnd> ends = farEndsAlongBlob(blob, {{5.0f, -3.0f}});
    ASSERT_EQ(ends.size(), 1u);
    ASSERT_TRUE(ends[0].valid);
    EXPECT_EQ(ends[0].start, cv::Point(5, 0));
    EXPECT_EQ(ends[0].end, cv::Point(15, 20));
    // 19 straight steps and one diagonal round the corner, then 9: 28 + sqrt 2.
    EXPECT_NEAR(ends[0].length, 28.0f + std::sqrt(2.0f), 1e-4f);
    ASSERT_FALSE(ends[0].path.empty());
    EXPECT_EQ(ends[0].path.front(), ends[0].end);
    EXPECT_EQ(ends[0].path.back(), ends[0].start);
    // Five cells back from the end along the path lies on the foot.
    const cv::Point2f back = pointBackAlongPath(ends[0].path, 5.0f);
    EXPECT_FLOAT_EQ(back.y, 20.0f);
    EXPECT_FLOAT_EQ(back.x, 10.0f);
    // Longer than the path: its last cell.
    EXPECT_EQ(pointBackAlongPath(ends[0].path, 1000.0f), cv::Point2f(5.0f, 0.0f));
}

// Two arms merged in one blob (a U): each source owns the cells nearer to it along the blob, so
// each far end is where the two meet, not the other arm's start.
TEST(BodyAnchors, TwoSourcesSplitAMergedBlob) {
    cv::Mat blob(14, 16, CV_8UC1, cv::Scalar(0));
    blob(cv::Rect(2, 0, 1, 11)).setTo(255);
    blob(cv::Rect(2, 10, 11, 1)).setTo(255);
    blob(cv::Rect(12, 0, 1, 11)).setTo(255);
    const std::vector<BlobFarEnd> ends = farEndsAlongBlob(blob, {{2.0f, 0.0f}, {12.0f, 0.0f}});
    ASSERT_EQ(ends.size(), 2u);
    ASSERT_TRUE(ends[0].valid && ends[1].valid);
    EXPECT_EQ(ends[0].start, cv::Point(2, 0));
    EXPECT_EQ(ends[1].start, cv::Point(12, 0));
    EXPECT_EQ(ends[0].end.y, 10);
    EXPECT_EQ(ends[1].end.y, 10);
    EXPECT_LE(ends[0].end.x, 7);
    EXPECT_GE(ends[1].end.x, 7);
    EXPECT_NEAR(ends[0].length, ends[1].length, 1.5f);
}

TEST(BodyAnchors, EmptyBlobGivesNoEnd) {
    const cv::Mat blob(8, 8, CV_8UC1, cv::Scalar(0));
    const std::vector<BlobFarEnd> ends = farEndsAlongBlob(blob, {{1.0f, 1.0f}});
    ASSERT_EQ(ends.size(), 1u);
    EXPECT_FALSE(ends[0].valid);
}

// A drawn person: a skin face the skin model learns, a clothed torso, and the right arm's
// shoulder and elbow (not drawn: the tests draw the arms).
struct DrawnPerson {
    TrackerTuning tune;
    cv::Scalar skinBgr{120, 150, 205}, clothBgr{60, 140, 40};
    FaceTrack face = faceAt({160, 60}, 25);
    cv::Mat img{240, 320, CV_8UC3, cv::Scalar(200, 200, 200)};
    SkinModel skin;
    cv::Point2f shoulder, elbow;
    static constexpr int kLevel = 60;

    DrawnPerson() {
        cv::circle(img, {160, 60}, 25, skinBgr, cv::FILLED);
        EXPECT_TRUE(skin.learn(img, cv::Rect(150, 50, 20, 20)));
        cv::rectangle(img, cv::Rect(100, 100, 120, 140), clothBgr, cv::FILLED);  // the torso
        shoulder = shoulderOf(face, 0, false, tune);
        elbow = shoulder + cv::Point2f(-8.0f, tune.upperArmFaceR * face.r);
    }
};

// One arm bare or in a sleeve.
TEST(BodyAnchors, UpperArmBareOnlyWhenItsSkinShows) {
    const DrawnPerson p;
    HandPair hands{};
    cv::Mat bare = p.img.clone(), sleeve = p.img.clone();
    cv::line(bare, p.shoulder, p.elbow, p.skinBgr, 18);
    cv::line(sleeve, p.shoulder, p.elbow, p.clothBgr, 18);
    const UpperArm b = findUpperArm(bare, p.face, 0, false, hands, p.skin, DrawnPerson::kLevel, p.tune);
    EXPECT_TRUE(b.bare);
    EXPECT_EQ(b.shoulder, p.shoulder);
    // The elbow lands within a capsule radius of the drawn one.
    EXPECT_LT(std::hypot(b.elbow.x - p.elbow.x, b.elbow.y - p.elbow.y), b.radius);
    EXPECT_FALSE(findUpperArm(sleeve, p.face, 0, false, hands, p.skin, DrawnPerson::kLevel, p.tune).bare);
    // Clothing that reads as skin: the chest is skin too, so no arm counts as bare.
    cv::Mat skinTop = bare.clone();
    cv::rectangle(skinTop, cv::Rect(100, 100, 120, 140), p.skinBgr, cv::FILLED);
    EXPECT_FALSE(findUpperArm(skinTop, p.face, 0, false, hands, p.skin, DrawnPerson::kLevel, p.tune).bare);
}

// A hand raised to the chin holds its bare forearm across the chest beside the upper arm. That
// skin is the forearm's, in front of the chest: with no hand tracked there the chest reads as
// skin and the arm as clothed; with the hand's chain along the forearm the chest is hidden, the
// arm is not judged (`seen` false), and HandTracker keeps what it knew of it.
TEST(BodyAnchors, AForearmAcrossTheChestLeavesTheArmBare) {
    DrawnPerson p;
    const cv::Point2f hand(165, 95);
    cv::line(p.img, p.shoulder, p.elbow, p.skinBgr, 18);
    cv::line(p.img, p.elbow, hand, p.skinBgr, 16);
    HandPair hands{};
    const UpperArm untracked = findUpperArm(p.img, p.face, 0, false, hands, p.skin, DrawnPerson::kLevel, p.tune);
    EXPECT_TRUE(untracked.seen);
    EXPECT_FALSE(untracked.bare);
    HandTrack& t = hands[0];
    t.active = true;
    t.pos = hand;
    t.r = 12;
    t.rings = straightChain(hand, t.r, p.elbow, 5, 0.62f * t.r);
    const UpperArm tracked = findUpperArm(p.img, p.face, 0, false, hands, p.skin, DrawnPerson::kLevel, p.tune);
    EXPECT_FALSE(tracked.seen);
    EXPECT_FALSE(tracked.bare);
}

// An arm's skin ending near the frame's side or top may go on beyond it; near the bottom it is a
// lowered hand's end.
TEST(BodyAnchors, AnEndAtTheSideOrTopMayGoOnBeyondTheFrame) {
    const cv::Size frame(640, 480);
    EXPECT_TRUE(endsAtSideOrTop({5, 240}, frame, 10));
    EXPECT_TRUE(endsAtSideOrTop({635, 240}, frame, 10));
    EXPECT_TRUE(endsAtSideOrTop({320, 9}, frame, 10));
    EXPECT_FALSE(endsAtSideOrTop({320, 475}, frame, 10));
    EXPECT_FALSE(endsAtSideOrTop({320, 240}, frame, 10));
    EXPECT_FALSE(endsAtSideOrTop({5, 240}, frame, 0));
}

// A person with bare arms for straightForearmHand: the right upper arm hangs bare to its elbow.
// Forearms are drawn by the tests.
struct BareArmScene : DrawnPerson {
    static constexpr float kHandR = 10.0f;

    BareArmScene() { cv::line(img, shoulder, elbow, skinBgr, 18); }
    /// A forearm from `from`, `length` px at `deg` (image angle), with a hand's disk at its end;
    /// returns the hand's centre.
    cv::Point2f drawForearm(cv::Point2f from, float deg, float length) {
        const float rad = deg * static_cast<float>(CV_PI) / 180.0f;
        const cv::Point2f hand = from + cv::Point2f(std::cos(rad), std::sin(rad)) * length;
        cv::line(img, from, hand, skinBgr, 14);
        cv::circle(img, hand, static_cast<int>(kHandR), skinBgr, cv::FILLED);
        return hand;
    }
    std::optional<cv::Point2f> hand(cv::Point2f from, cv::Point2f up, const HandTrack& other = HandTrack{}) const {
        return straightForearmHand(img, skin, kLevel, from, up, kHandR, face, other, tune);
    }
};

float distance(cv::Point2f a, cv::Point2f b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(StraightForearm, ThePalmIsOneRadiusInFromTheArmsEnd) {
    BareArmScene s;
    const cv::Point2f drawn = s.drawForearm(s.elbow, -20.0f, 85.0f);
    const auto palm = s.hand(s.elbow, s.shoulder);
    ASSERT_TRUE(palm.has_value());
    // Within a sample step (a quarter of R1) and the rounding of the drawn disk.
    EXPECT_LT(distance(*palm, drawn), 0.4f * BareArmScene::kHandR);
}

// Fig. 7, 1-b with bare forearms: two forearms cross in an X. Each elbow's straight run goes on
// through the other forearm to its own hand (drawn clear of the other arm: a hand lying on it
// would run on into its skin).
TEST(StraightForearm, CrossedForearmsEachRunOnToTheirOwnHand) {
    const TrackerTuning tune;
    const cv::Scalar skinBgr(120, 150, 205);
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
    const FaceTrack face = faceAt({320, 80}, 30);
    cv::circle(img, {320, 80}, 30, skinBgr, cv::FILLED);
    SkinModel skin;
    ASSERT_TRUE(skin.learn(img, cv::Rect(310, 70, 20, 20)));
    const float handR = 10.0f, length = 120.0f;
    const cv::Point2f elbows[2] = {{240, 300}, {400, 300}};
    const float degs[2] = {-25.0f, 205.0f};
    cv::Point2f hands[2];
    for (int h = 0; h < 2; ++h) {
        const float rad = degs[h] * static_cast<float>(CV_PI) / 180.0f;
        hands[h] = elbows[h] + cv::Point2f(std::cos(rad), std::sin(rad)) * length;
        cv::line(img, elbows[h], hands[h], skinBgr, 10);
        cv::circle(img, hands[h], static_cast<int>(handR), skinBgr, cv::FILLED);
    }
    for (int h = 0; h < 2; ++h) {
        const cv::Point2f shoulder = elbows[h] - cv::Point2f(0, 100);
        const auto palm = straightForearmHand(img, skin, BareArmScene::kLevel, elbows[h], shoulder, handR, face,
                                              HandTrack{}, tune);
        ASSERT_TRUE(palm.has_value()) << "hand " << h;
        EXPECT_LT(distance(*palm, hands[h]), 0.4f * handR) << "hand " << h;
    }
}

TEST(StraightForearm, NoHandWhereTheLongestRunIsSpoilt) {
    {
        // Into the face (a hand raised to it): the face's skin is not the arm's.
        BareArmScene s;
        const cv::Point2f toFace = s.face.pos - s.elbow;
        const float deg = std::atan2(toFace.y, toFace.x) * 180.0f / static_cast<float>(CV_PI);
        s.drawForearm(s.elbow, deg, std::hypot(toFace.x, toFace.y));
        EXPECT_FALSE(s.hand(s.elbow, s.shoulder).has_value());
    }
    {
        // Through the other hand, lying on this forearm (Fig. 7, 2-a): its end is not known.
        BareArmScene s;
        const cv::Point2f drawn = s.drawForearm(s.elbow, -20.0f, 85.0f);
        HandTrack other;
        other.active = true;
        other.pos = s.elbow + (drawn - s.elbow) * 0.5f;
        other.r = BareArmScene::kHandR;
        EXPECT_FALSE(s.hand(s.elbow, s.shoulder, other).has_value());
        other.active = false;
        EXPECT_TRUE(s.hand(s.elbow, s.shoulder, other).has_value());
    }
    {
        // Skin on out of a forearm's reach: an arm run into the room's skin.
        BareArmScene s;
        s.drawForearm(s.elbow, 0.0f, 1.1f * s.tune.maxForearmFromElbowFaceR * s.face.r);
        EXPECT_FALSE(s.hand(s.elbow, s.shoulder).has_value());
    }
    {
        // Ending within an R1 of the frame's side: the skin may go on beyond it (the room's,
        // beside the person). As near the bottom it is a lowered hand.
        const float gap = 7.0f;  // px between the hand's disk and the frame's edge
        BareArmScene s;
        s.drawForearm(s.elbow, 180.0f, s.elbow.x - gap - BareArmScene::kHandR);
        EXPECT_FALSE(s.hand(s.elbow, s.shoulder).has_value());
        s.tune.armEndEdgeMarginR1 = 0.0f;
        EXPECT_TRUE(s.hand(s.elbow, s.shoulder).has_value());
        BareArmScene low;
        const float down = static_cast<float>(low.img.rows) - gap - BareArmScene::kHandR - low.elbow.y;
        low.drawForearm(low.elbow, 90.0f, down);
        EXPECT_TRUE(low.hand(low.elbow, low.shoulder).has_value());
    }
    {
        // No forearm at all (a sleeve): nothing but stubs of the upper arm's width.
        BareArmScene s;
        EXPECT_FALSE(s.hand(s.elbow, s.shoulder).has_value());
    }
}

}  // namespace
}  // namespace hd
