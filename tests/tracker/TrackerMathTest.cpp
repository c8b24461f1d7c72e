// Exact unit tests of the tracker's pure math: Eq. 1-4, z, angles, roll, hysteresis, histograms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "tracker/Centroid.h"
#include "tracker/ChainModel.h"
#include "tracker/GridMorphology.h"
#include "tracker/HandShapeClassifier.h"
#include "tracker/PointMath.h"
#include "tracker/SkinModel.h"

namespace hd {
namespace {

// ---- Eq. 1 / Eq. 2 ------------------------------------------------------------------------
TEST(Centroid, EmptyMaskHasNoCentroid) {
    EXPECT_FALSE(maskCentroid(cv::Mat()).valid());
    EXPECT_FALSE(maskCentroid(cv::Mat::zeros(8, 8, CV_8UC1)).valid());
}

TEST(Centroid, WrongTypeHasNoCentroid) { EXPECT_FALSE(maskCentroid(cv::Mat::ones(4, 4, CV_32FC1)).valid()); }

TEST(Centroid, MeanOfSetPixels) {
    cv::Mat m = cv::Mat::zeros(10, 10, CV_8UC1);
    m.at<std::uint8_t>(2, 3) = 255;  // (x=3, y=2)
    m.at<std::uint8_t>(6, 7) = 1;    // any non-zero counts as one pixel
    const Centroid c = maskCentroid(m);
    ASSERT_TRUE(c.valid());
    EXPECT_DOUBLE_EQ(c.mass, 2.0);
    EXPECT_FLOAT_EQ(c.p.x, 5.0f);
    EXPECT_FLOAT_EQ(c.p.y, 4.0f);
}

TEST(Centroid, AccumulatorMatchesMask) {
    CentroidAccumulator a;
    EXPECT_FALSE(a.result().valid());
    a.add(3, 2);
    a.add(7, 6);
    EXPECT_FLOAT_EQ(a.result().p.x, 5.0f);
    EXPECT_FLOAT_EQ(a.result().p.y, 4.0f);
}

// ---- Eq. 3 --------------------------------------------------------------------------------
TEST(Blend, WeightedMean) {
    const Centroid c{{0, 0}, 10}, e{{10, 20}, 5};
    const auto p = blendCentroids(c, e, 3.0f, 1.0f);
    ASSERT_TRUE(p);
    EXPECT_FLOAT_EQ(p->x, 2.5f);
    EXPECT_FLOAT_EQ(p->y, 5.0f);
}

TEST(Blend, OneSideMissingGivesTheOther) {
    const Centroid none{}, e{{10, 20}, 5};
    EXPECT_EQ(*blendCentroids(none, e, 0.6f, 0.4f), cv::Point2f(10, 20));
    EXPECT_EQ(*blendCentroids(e, none, 0.6f, 0.4f), cv::Point2f(10, 20));
    EXPECT_FALSE(blendCentroids(none, none, 0.6f, 0.4f));
}

TEST(Blend, ZeroOrNegativeWeights) {
    const Centroid c{{0, 0}, 10}, e{{10, 20}, 5};
    EXPECT_EQ(*blendCentroids(c, e, 0.0f, 1.0f), cv::Point2f(10, 20));
    EXPECT_EQ(*blendCentroids(c, e, 1.0f, -2.0f), cv::Point2f(0, 0));
    EXPECT_EQ(*blendCentroids(c, e, 0.0f, 0.0f), cv::Point2f(0, 0));  // falls back to the colour centroid
}

// ---- z ------------------------------------------------------------------------------------
// length() replaced std::hypot in the tracker's loops on the promise of the same bits: every
// figure the tracker reports depends on it.
TEST(Length, GivesStdHypotsBits) {
    cv::RNG rng(11);
    int checked = 0;
    for (int k = 0; k < 200000; ++k) {
        // Grid-sized offsets, and any finite floats (tiny, huge, negative) from random bits.
        float x = static_cast<float>(rng.uniform(-2000.0, 2000.0)), y = static_cast<float>(rng.uniform(-2000.0, 2000.0));
        if (k % 2) {
            const std::uint32_t a = rng.next(), b = rng.next();
            std::memcpy(&x, &a, sizeof x);
            std::memcpy(&y, &b, sizeof y);
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
        }
        const float want = std::hypot(x, y), got = length(x, y);
        ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0) << x << ", " << y << ": " << want << " vs " << got;
        ++checked;
    }
    EXPECT_GT(checked, 190000);
    EXPECT_EQ(length(3.0f, -4.0f), 5.0f);
    EXPECT_EQ(dist({1.0f, 1.0f}, {4.0f, 5.0f}), 5.0f);
}

TEST(Depth, ZIsRadiusRatio) {
    EXPECT_FLOAT_EQ(zFromRadius(12, 10), 1.2f);
    EXPECT_FLOAT_EQ(zFromRadius(10, 10), 1.0f);
    EXPECT_FLOAT_EQ(zFromRadius(10, 0), 1.0f);
    EXPECT_FLOAT_EQ(zFromRadius(NAN, 10), 1.0f);
}

// ---- angles -------------------------------------------------------------------------------
TEST(Angles, WrapAtPlusMinus180) {
    EXPECT_FLOAT_EQ(wrapAngleDeg(180.0f), 180.0f);
    EXPECT_FLOAT_EQ(wrapAngleDeg(-180.0f), 180.0f);
    EXPECT_FLOAT_EQ(wrapAngleDeg(190.0f), -170.0f);
    EXPECT_FLOAT_EQ(wrapAngleDeg(-190.0f), 170.0f);
    EXPECT_FLOAT_EQ(wrapAngleDeg(720.0f), 0.0f);
    EXPECT_FLOAT_EQ(wrapAngleDeg(INFINITY), 0.0f);
    EXPECT_FLOAT_EQ(angleDiffDeg(-175.0f, 175.0f), 10.0f);
    EXPECT_FLOAT_EQ(angleDiffDeg(175.0f, -175.0f), -10.0f);
}

cv::Moments ellipseMoments(float rollDeg) {
    cv::Mat m = cv::Mat::zeros(200, 200, CV_8UC1);
    // cv::ellipse turns clockwise on screen for positive angles: a counter-clockwise roll is -roll.
    cv::ellipse(m, cv::Point(100, 100), cv::Size(30, 60), -rollDeg, 0, 360, 255, cv::FILLED);
    return cv::moments(m, true);
}

TEST(Roll, UprightEllipseIsZero) {
    const cv::Moments m = ellipseMoments(0);
    EXPECT_NEAR(uprightRollDeg(m.mu20, m.mu02, m.mu11), 0.0f, 0.5f);
    EXPECT_NEAR(elongation(m.mu20, m.mu02, m.mu11), 2.0f, 0.05f);
}

TEST(Roll, SignIsCounterClockwise) {
    for (float roll : {-40.0f, -15.0f, 10.0f, 30.0f}) {
        const cv::Moments m = ellipseMoments(roll);
        EXPECT_NEAR(uprightRollDeg(m.mu20, m.mu02, m.mu11), roll, 1.0f) << roll;
    }
}

TEST(Roll, DegenerateBlobIsZero) {
    EXPECT_FLOAT_EQ(uprightRollDeg(5, 5, 0), 0.0f);
    EXPECT_FLOAT_EQ(elongation(0, 0, 0), 1.0f);
}

// ---- Eq. 4 --------------------------------------------------------------------------------
TEST(Ring, TouchesParentOnTheLineToItsMeasurement) {
    // Parent at the origin, R1 = 3, R2 = 2, ring measured 10 px away along +x: X2 = (5, 0).
    const cv::Point2f p = placeRing({0, 0}, 3, {10, 0}, 2, {0, 1});
    EXPECT_FLOAT_EQ(p.x, 5.0f);
    EXPECT_FLOAT_EQ(p.y, 0.0f);
    // Measured too close (inside the parent): pushed out to touching distance.
    const cv::Point2f q = placeRing({0, 0}, 3, {0, -1}, 2, {0, 1});
    EXPECT_FLOAT_EQ(q.x, 0.0f);
    EXPECT_FLOAT_EQ(q.y, -5.0f);
}

TEST(Ring, ZeroDistanceUsesFallbackDirection) {
    const cv::Point2f p = placeRing({4, 4}, 3, {4, 4}, 2, {-2, 0});  // D' = 0
    EXPECT_FLOAT_EQ(p.x, -1.0f);
    EXPECT_FLOAT_EQ(p.y, 4.0f);
    const cv::Point2f q = placeRing({4, 4}, 3, {4, 4}, 2, {0, 0});  // no direction at all: straight down
    EXPECT_FLOAT_EQ(q.x, 4.0f);
    EXPECT_FLOAT_EQ(q.y, 9.0f);
}

TEST(Ring, ChainRelaxesToTouchingRings) {
    std::vector<SupportRing> rings = straightChain({0, 0}, 4, {0, 100}, 3, 2);
    ASSERT_EQ(rings.size(), 3u);
    EXPECT_FLOAT_EQ(rings[0].y, 6.0f);
    EXPECT_FLOAT_EQ(rings[1].y, 10.0f);
    EXPECT_FLOAT_EQ(rings[2].y, 14.0f);
    // Move the hand 10 px right: every ring is pulled to touch its parent again.
    relaxChain({10, 0}, 4, rings, {{0, 6}, {0, 10}, {0, 14}}, {0, 1});
    cv::Point2f parent(10, 0);
    float parentR = 4;
    for (const SupportRing& r : rings) {
        EXPECT_NEAR(std::hypot(r.x - parent.x, r.y - parent.y), parentR + r.radius, 1e-4);
        parent = {r.x, r.y};
        parentR = r.radius;
    }
}

// ---- hand shape ---------------------------------------------------------------------------
TEST(Shape, EmptyInputsGiveEmptyHistograms) {
    const ShapeHistogram h = radialHistogram({}, {0, 0}, 1.0f);
    for (float v : h) EXPECT_EQ(v, 0.0f);
    const ShapeHistogram m = maskShapeHistogram(cv::Mat::zeros(10, 10, CV_8UC1));
    for (float v : m) EXPECT_EQ(v, 0.0f);
    EXPECT_FLOAT_EQ(histogramDistance(h, m), 1.0f);
}

TEST(Shape, RadialHistogramBins) {
    // Two points at r = 1 (bin 5 of 10 over [0, 2]) and one beyond 2 (last bin).
    const ShapeHistogram h = radialHistogram({{1, 0}, {0, 1}, {5, 0}}, {0, 0}, 1.0f);
    EXPECT_FLOAT_EQ(h[5], 2.0f / 3.0f);
    EXPECT_FLOAT_EQ(h[9], 1.0f / 3.0f);
    EXPECT_FLOAT_EQ(histogramDistance(h, h), 0.0f);
}

TEST(Shape, DefaultTemplatesClassifyDrawnShapes) {
    HandShapeClassifier c;
    EXPECT_EQ(c.vote(defaultOpenTemplate()), HandShape::Open);
    EXPECT_EQ(c.vote(defaultFistTemplate()), HandShape::Fist);
    cv::Mat disk = cv::Mat::zeros(60, 60, CV_8UC1);
    cv::circle(disk, {30, 30}, 12, 255, cv::FILLED);
    EXPECT_EQ(c.vote(maskShapeHistogram(disk)), HandShape::Fist);
    EXPECT_EQ(c.vote(ShapeHistogram{}), HandShape::Unknown);
}

TEST(Hysteresis, FlipsOnlyAfterEnoughVotes) {
    ShapeHysteresis h(3);
    EXPECT_EQ(h.update(HandShape::Unknown), HandShape::Unknown);
    EXPECT_EQ(h.update(HandShape::Open), HandShape::Open);  // first decision at once
    EXPECT_TRUE(h.changed());
    EXPECT_EQ(h.update(HandShape::Fist), HandShape::Open);
    EXPECT_EQ(h.update(HandShape::Fist), HandShape::Open);
    EXPECT_FALSE(h.changed());
    EXPECT_EQ(h.update(HandShape::Unknown), HandShape::Open);  // unknown neither confirms nor resets
    EXPECT_EQ(h.update(HandShape::Fist), HandShape::Fist);
    EXPECT_TRUE(h.changed());
    // An interrupted run starts over.
    EXPECT_EQ(h.update(HandShape::Open), HandShape::Fist);
    EXPECT_EQ(h.update(HandShape::Fist), HandShape::Fist);
    EXPECT_EQ(h.update(HandShape::Open), HandShape::Fist);
    EXPECT_EQ(h.update(HandShape::Open), HandShape::Fist);
    EXPECT_EQ(h.update(HandShape::Open), HandShape::Open);
}

}  // namespace
}  // namespace hd

namespace hd {
namespace {

// Chroma common behind the person loses its weight; skin chroma absent from the background keeps it.
TEST(SkinModelBackground, RatioSuppressesBackgroundChroma) {
    cv::Mat face(32, 32, CV_8UC3, cv::Scalar(120, 150, 205));      // skin (BGR)
    face(cv::Rect(0, 0, 32, 12)).setTo(cv::Scalar(150, 200, 170));  // a third: pale green wall
    SkinModel skin;
    ASSERT_TRUE(skin.learn(face, cv::Rect(0, 0, 32, 32)));
    auto probOf = [&](cv::Scalar bgr) {
        cv::Mat px(1, 1, CV_8UC3, bgr), ycc;
        cv::cvtColor(px, ycc, cv::COLOR_BGR2YCrCb);
        const cv::Vec3b v = ycc.at<cv::Vec3b>(0, 0);
        return static_cast<int>(skin.probability(v[0], v[1], v[2]));
    };
    const int wallBefore = probOf(cv::Scalar(150, 200, 170));
    const int skinBefore = probOf(cv::Scalar(120, 150, 205));
    EXPECT_GT(wallBefore, 100);
    cv::Mat wall(32, 32, CV_8UC3, cv::Scalar(150, 200, 170)), wallYcc;
    cv::cvtColor(wall, wallYcc, cv::COLOR_BGR2YCrCb);
    ASSERT_TRUE(skin.setBackground(wallYcc, {}));
    EXPECT_TRUE(skin.hasBackground());
    EXPECT_LT(probOf(cv::Scalar(150, 200, 170)), wallBefore / 4);
    EXPECT_GE(probOf(cv::Scalar(120, 150, 205)), skinBefore * 9 / 10);
    // Too few samples: refused, model unchanged.
    EXPECT_FALSE(skin.setBackground(cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 0)), {}));
    skin.clearBackground();
    EXPECT_FALSE(skin.hasBackground());
    EXPECT_EQ(probOf(cv::Scalar(150, 200, 170)), wallBefore);
}

// One pixel of a BGR image: skin where its colour is; a point off the image is no skin.
TEST(SkinModelPixel, SkinWhereTheSkinIsNothingOffTheImage) {
    cv::Mat img(20, 20, CV_8UC3, cv::Scalar(200, 60, 40));      // a blue room
    img(cv::Rect(5, 5, 10, 10)).setTo(cv::Scalar(120, 150, 205));  // a hand (BGR)
    SkinModel skin;
    ASSERT_TRUE(skin.learn(img, cv::Rect(5, 5, 10, 10)));
    EXPECT_TRUE(skin.isSkin(img, {9, 9}, 100));
    EXPECT_FALSE(skin.isSkin(img, {1, 1}, 100));
    EXPECT_FALSE(skin.isSkin(img, {-1, 9}, 100));
    EXPECT_FALSE(skin.isSkin(img, {9, 20}, 100));
    EXPECT_TRUE(skin.isSkin(cv::Vec3b(120, 150, 205), 100));
    EXPECT_FALSE(skin.isSkin(cv::Vec3b(200, 60, 40), 100));
}

// The one-pixel conversion is OpenCV's, to the last bit, for every 8-bit colour.
TEST(SkinModelPixel, OnePixelYCrCbIsCvtColorsForEveryColour) {
    cv::Mat all(4096, 4096, CV_8UC3);
    for (int i = 0; i < 1 << 24; ++i)
        all.at<cv::Vec3b>(i >> 12, i & 4095) = cv::Vec3b(static_cast<std::uint8_t>(i & 255),
                                                         static_cast<std::uint8_t>((i >> 8) & 255),
                                                         static_cast<std::uint8_t>(i >> 16));
    cv::Mat ycc;
    cv::cvtColor(all, ycc, cv::COLOR_BGR2YCrCb);
    int mismatches = 0;
    for (int i = 0; i < 1 << 24; ++i)
        mismatches += SkinModel::yCrCbOf(all.at<cv::Vec3b>(i >> 12, i & 4095)) != ycc.at<cv::Vec3b>(i >> 12, i & 4095);
    EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace hd

namespace hd {
namespace {

// Finger reach: a drawn fist reaches about one palm radius, a drawn open hand well beyond;
// cells on the forearm side (a bare forearm) are left out.
TEST(FingerReach, FistShortOpenLongForearmIgnored) {
    cv::Mat fist = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::circle(fist, cv::Point(20, 20), 6, 255, cv::FILLED);
    // A forearm leaving the fist downwards.
    cv::Mat fistArm = fist.clone();
    cv::rectangle(fistArm, cv::Point(16, 20), cv::Point(24, 39), 255, cv::FILLED);
    cv::Mat open = fist.clone();
    for (int dx : {-6, -2, 2, 6}) cv::line(open, cv::Point(20 + dx / 2, 20), cv::Point(20 + dx, 7), 255, 2);
    const cv::Point2f c(20, 20), away(0, -1);
    const float rf = fingerReach(fist, c, 6.0f, away);
    EXPECT_GT(rf, 0.8f);
    EXPECT_LE(rf, kFistReach);
    EXPECT_NEAR(fingerReach(fistArm, c, 6.0f, away), rf, 1e-4f);
    EXPECT_GE(fingerReach(open, c, 6.0f, away), kOpenReach);
    // A forearm on the side the chain calls "away" (wrong chain direction): as wide as a forearm and
    // longer than any finger, so it is a limb, left out of the reach; the thin fingers above are not.
    cv::Mat fistArmUp = fist.clone();
    cv::rectangle(fistArmUp, cv::Point(16, 0), cv::Point(24, 20), 255, cv::FILLED);
    EXPECT_LE(fingerReach(fistArmUp, c, 6.0f, away), kFistReach);
    // Undefined: empty mask, tiny palm, wrong type.
    EXPECT_EQ(fingerReach(cv::Mat(), c, 6.0f, away), 0.0f);
    EXPECT_EQ(fingerReach(fist, c, 0.5f, away), 0.0f);
    EXPECT_EQ(fingerReach(cv::Mat::ones(8, 8, CV_32FC1), c, 6.0f, away), 0.0f);
    // The vote: reach decides outside the dead zone, the histograms inside it.
    HandShapeClassifier cls;
    const ShapeHistogram openH = defaultOpenTemplate();
    EXPECT_EQ(cls.vote(openH, kFistReach - 0.05f), HandShape::Fist);
    EXPECT_EQ(cls.vote(defaultFistTemplate(), kOpenReach + 0.05f), HandShape::Open);
    EXPECT_EQ(cls.vote(openH, 0.0f), cls.vote(openH));
}

// The forearm the mask shows overrides the chain's direction: a fist with its wrist leaving to the
// upper left, while the chain (its first ring on the wrong side of a forearm pointing at the
// camera) says the fingers point to the upper right, still reads as a fist.
TEST(FingerReach, TheForearmInTheMaskOverridesTheChain) {
    cv::Mat fist = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::circle(fist, cv::Point(20, 20), 6, 255, cv::FILLED);
    cv::line(fist, cv::Point(20, 20), cv::Point(6, 6), 255, 7);
    const cv::Point2f c(20, 20);
    EXPECT_LE(fingerReach(fist, c, 6.0f, cv::Point2f(1, -1)), kFistReach);  // the chain: wrong
    EXPECT_LE(fingerReach(fist, c, 6.0f, cv::Point2f(1, 1)), kFistReach);   // the chain: right
    // Without a forearm beyond the palm the chain's direction stands: thin fingers up still read open.
    cv::Mat open = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::circle(open, cv::Point(20, 20), 6, 255, cv::FILLED);
    for (int dx : {-6, -2, 2, 6}) cv::line(open, cv::Point(20 + dx / 2, 20), cv::Point(20 + dx, 7), 255, 2);
    EXPECT_GE(fingerReach(open, c, 6.0f, cv::Point2f(0, -1)), kOpenReach);
}

// Finger cells: what the palm's opening removes. A squarish fist (its corners reach past
// kOpenReach) has almost none and votes fist once they are counted; an open hand's fingers are
// most of what the opening removes, and it still votes open.
TEST(FingerCellShare, SquarishFistHasNoFingersOpenHandHas) {
    cv::Mat fist = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::rectangle(fist, cv::Point(12, 14), cv::Point(28, 26), 255, cv::FILLED);
    cv::rectangle(fist, cv::Point(14, 12), cv::Point(26, 28), 255, cv::FILLED);
    for (const cv::Point corner : {cv::Point(14, 14), cv::Point(26, 14), cv::Point(14, 26), cv::Point(26, 26)})
        cv::circle(fist, corner, 2, 255, cv::FILLED);
    cv::Mat open = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::circle(open, cv::Point(20, 20), 6, 255, cv::FILLED);
    for (int dx : {-6, -2, 2, 6}) cv::line(open, cv::Point(20 + dx / 2, 20), cv::Point(20 + dx, 7), 255, 2);
    cv::Mat fistCore, openCore;
    openEllipse5(fist, fistCore);
    openEllipse5(open, openCore);
    const cv::Point2f c(20, 20), away(0, -1);
    cv::Point2f fistSide, openSide;
    const float fistReach = fingerReach(fist, c, 7.5f, away, &fistSide);  // the grid's inscribed disk is a little short
    EXPECT_NEAR(fistSide.y, -1.0f, 1e-6f);  // no forearm in the mask: the chain's side, made unit
    const float openReach = fingerReach(open, c, 6.0f, away, &openSide);
    const float fistShare = fingerCellShare(fist, fistCore, c, fistSide);
    const float openShare = fingerCellShare(open, openCore, c, openSide);
    EXPECT_LT(fistShare, 0.02f);
    EXPECT_GT(openShare, 0.15f);
    EXPECT_GT(fistReach, kOpenReach);  // the corners: alone, the reach calls this square open
    // Counted, the finger cells take it out of the open votes (into the dead zone, where the
    // histograms decide); the open hand stays open.
    EXPECT_LT(reachWithFingerCells(fistReach, fistShare), kOpenReach);
    EXPECT_GE(reachWithFingerCells(openReach, openShare), kOpenReach);
    HandShapeClassifier cls;
    EXPECT_EQ(cls.update(defaultFistTemplate(), reachWithFingerCells(fistReach, fistShare)), HandShape::Fist);
    EXPECT_EQ(HandShapeClassifier().update(defaultFistTemplate(), fistReach), HandShape::Open);  // reach alone
    // Undefined: empty, another type, sizes that differ.
    EXPECT_EQ(fingerCellShare(cv::Mat(), cv::Mat(), c, away), 0.0f);
    EXPECT_EQ(fingerCellShare(cv::Mat::ones(8, 8, CV_32FC1), cv::Mat::ones(8, 8, CV_32FC1), c, away), 0.0f);
    EXPECT_EQ(fingerCellShare(fist, cv::Mat::zeros(10, 10, CV_8UC1), c, away), 0.0f);
    // No core at all: every own cell counts, on every side with a zero side.
    EXPECT_EQ(fingerCellShare(fist, cv::Mat::zeros(40, 40, CV_8UC1), c, cv::Point2f(0, 0)), 1.0f);
}

// The wrist that leaves a fist is as thin as a finger, so the palm's opening removes it too: counted
// on every side, it made a fist on the wheel vote open (the tuning set plain-s2, `drive`). On the
// forearm's side it is no finger.
TEST(FingerCellShare, TheWristOnTheForearmSideIsNoFinger) {
    cv::Mat fist = cv::Mat::zeros(40, 40, CV_8UC1);
    cv::rectangle(fist, cv::Point(13, 13), cv::Point(27, 27), 255, cv::FILLED);
    cv::rectangle(fist, cv::Point(18, 28), cv::Point(21, 33), 255, cv::FILLED);  // the wrist, below
    cv::Mat core;
    openEllipse5(fist, core);
    const cv::Point2f c(20, 20);
    const float everySide = fingerCellShare(fist, core, c, cv::Point2f(0, 0));
    const float fingersUp = fingerCellShare(fist, core, c, cv::Point2f(0, -1));
    EXPECT_GT(everySide, 0.06f);
    EXPECT_LT(fingersUp, 0.02f);
    // The side is a half-plane: the wrist counts again where the fingers are said to point down.
    EXPECT_GT(fingerCellShare(fist, core, c, cv::Point2f(0, 1)), 0.06f);
}

}  // namespace
}  // namespace hd
