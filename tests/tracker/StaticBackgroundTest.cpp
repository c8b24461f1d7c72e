// StaticBackground (what never moves, learnt while tracking) and the face candidates' checks of
// FaceAcquisition / FaceDetector: a skin-coloured wall is no face, a drawn face is.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "DrawnScene.h"
#include "tracker/FaceAcquisition.h"
#include "tracker/FaceDetector.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

const cv::Scalar kSkinBgr{120, 150, 205};
const cv::Scalar kWall{90, 110, 60};

// A wall with a skin-coloured patch on the left; a skin-coloured disk (a hand) at `hand`.
cv::Mat room(cv::Point hand) {
    cv::Mat img(240, 320, CV_8UC3, kWall);
    cv::rectangle(img, cv::Rect(10, 120, 80, 100), kSkinBgr, cv::FILLED);
    cv::circle(img, hand, 10, kSkinBgr, cv::FILLED);
    return img;
}

TEST(StaticBackground, NothingIsStaticBeforeItHasStayedStillLongEnough) {
    const TrackerTuning tuning;
    StaticBackground bg(tuning);
    bg.update(room({200, 100}), 1);
    EXPECT_FALSE(bg.isStatic({50, 170}));
    EXPECT_FLOAT_EQ(bg.staticShare({50, 170}, 20), 0.0f);
    for (int i = 0; i < tuning.staticStillFrames - 2 * tuning.staticUpdateFrames; ++i) bg.update(room({200, 100}), 1);
    EXPECT_FALSE(bg.isStatic({50, 170}));
}

TEST(StaticBackground, AStillPatchIsStaticAMovingHandIsNot) {
    const TrackerTuning tuning;
    StaticBackground bg(tuning);
    const int frames = tuning.staticStillFrames + 4 * tuning.staticUpdateFrames;
    cv::Point hand;
    for (int i = 0; i < frames; ++i) {
        // The hand circles over the wall, 40 px round, one turn in 60 frames.
        const double a = 2.0 * CV_PI * i / 60.0;
        hand = cv::Point(220 + static_cast<int>(40 * std::cos(a)), 100 + static_cast<int>(40 * std::sin(a)));
        bg.update(room(hand), 1);
    }
    EXPECT_TRUE(bg.isStatic({50, 170}));
    EXPECT_GT(bg.staticShare({50, 170}, 20), 0.95f);
    EXPECT_LT(bg.staticShare(cv::Point2f(hand), 10), 0.5f);
    EXPECT_TRUE(bg.diskOnStatic({50, 170}, 20));
    EXPECT_FALSE(bg.diskOnStatic(cv::Point2f(hand), 10));
    // The wall is static too, but not skin: the ring test sees skin only on the patch.
    SkinModel skin;
    const int level = skinLevel(0.3f);
    ASSERT_TRUE(skin.learn(room({200, 100}), cv::Rect(20, 130, 60, 80)));
    EXPECT_GT(bg.staticSkinShare({50, 170}, 12, 25, skin, level), 0.9f);
    EXPECT_LT(bg.staticSkinShare({250, 40}, 12, 25, skin, level), 0.1f);
    // The mask for the acquisition's reduced frame.
    const cv::Mat mask = bg.staticMask({96, 72});
    EXPECT_EQ(mask.at<std::uint8_t>(51, 15), 255);
    // A part of it (the tracker's arm-end check asks for the cells about one arm) is its crop.
    const cv::Rect part(5, 40, 30, 20);
    EXPECT_EQ(cv::norm(bg.staticMask({96, 72}, part), mask(part), cv::NORM_INF), 0.0);
}

TEST(StaticBackground, SamplesOnlyEveryFewFramesAndRestartsOnANewSize) {
    TrackerTuning tuning;
    tuning.staticUpdateFrames = 4;
    tuning.staticStillFrames = 8;
    StaticBackground bg(tuning);
    const cv::Mat img = room({200, 100});
    bg.update(img, 1);  // first sample
    for (int i = 0; i < 7; ++i) bg.update(img, 1);
    EXPECT_FALSE(bg.isStatic({50, 170}));  // one more sample (the 5th frame): 4 frames still
    bg.update(img, 3);  // 3 frames since the last update, 6 since the last sample: sampled, 10 still
    EXPECT_TRUE(bg.isStatic({50, 170}));
    EXPECT_EQ(bg.stillFrames()[static_cast<std::size_t>(34 * bg.gridSize().width + 10)], 10);
    cv::Mat big;
    cv::resize(img, big, {640, 480}, 0, 0, cv::INTER_NEAREST);
    bg.update(big, 1);
    EXPECT_FALSE(bg.isStatic({100, 340}));
    EXPECT_EQ(bg.gridSize().width, tuning.staticGridCells);
}

TEST(FaceCandidates, AFlatSkinColouredPatchHasNoEyesADrawnFaceHas) {
    const TrackerTuning tuning;
    const cv::Mat wall = room({200, 100});
    EXPECT_FALSE(hasEyeFeatures(wall, cv::Rect(20, 130, 40, 52), tuning));
    // A patch beside a darker one: dark on one side only.
    cv::Mat edge = wall.clone();
    cv::rectangle(edge, cv::Rect(10, 120, 30, 100), cv::Scalar(60, 80, 120), cv::FILLED);
    EXPECT_FALSE(hasEyeFeatures(edge, cv::Rect(20, 130, 40, 52), tuning));
    const test::DrawnScene s;
    const cv::Mat face = test::drawScene(s);
    const cv::Rect r(static_cast<int>(s.face.x - s.faceRadius), static_cast<int>(s.face.y - 1.2f * s.faceRadius),
                     static_cast<int>(2 * s.faceRadius), static_cast<int>(2.6f * s.faceRadius));
    EXPECT_TRUE(hasEyeFeatures(face, r, tuning));
}

TEST(FaceCandidates, ABlobMergedWithAPatchGivesWayToTheCascadesFace) {
    const TrackerTuning tuning;
    // The face alone: the cascade's face is about the blob's width, centred on it.
    EXPECT_TRUE(blobAgreesWithFace(cv::Rect(136, 40, 50, 65), cv::Rect(134, 45, 52, 52), tuning));
    // The face and the wall's patch beside it, one blob 80 px wide: the cascade's face wins.
    EXPECT_FALSE(blobAgreesWithFace(cv::Rect(151, 13, 80, 104), cv::Rect(135, 46, 52, 52), tuning));
    // As wide, but off to one side.
    EXPECT_FALSE(blobAgreesWithFace(cv::Rect(100, 40, 50, 65), cv::Rect(125, 45, 50, 50), tuning));
}

TEST(FaceCandidates, TheCascadeFindsNoFaceOnASkinColouredWall) {
    if (findFaceCascade().empty()) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
    FaceDetector detector("", 160);
    ASSERT_TRUE(detector.available());
    cv::Mat wall(480, 640, CV_8UC3, kSkinBgr);
    cv::randn(wall, kSkinBgr, cv::Scalar(2, 2, 2));
    EXPECT_FALSE(detector.verify(wall, cv::Rect(200, 100, 80, 100), FaceVerifyParams{}).has_value());
    EXPECT_FALSE(detector.verify(wall, cv::Rect(0, 0, 1, 1), FaceVerifyParams{}).has_value());
    EXPECT_FALSE(detector.verify(cv::Mat(), cv::Rect(0, 0, 10, 10), FaceVerifyParams{}).has_value());
}

}  // namespace
}  // namespace hd
