// Bad input to the tracker: clear states, never a crash, never a NaN.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "DrawnScene.h"
#include "tracker/Tracker.h"

namespace hd {
namespace {

void expectAllLost(const MotionFrame& f) {
    for (PartId p : kAllParts) {
        EXPECT_EQ(f[p].state, TrackState::Lost) << toString(p);
        EXPECT_EQ(f[p].confidence, 0.0f);
    }
}

void expectFinite(const MotionFrame& f) {
    for (PartId p : kAllParts) {
        EXPECT_TRUE(std::isfinite(f[p].x) && std::isfinite(f[p].y) && std::isfinite(f[p].z) && std::isfinite(f[p].radius) &&
                    std::isfinite(f[p].rollDeg));
    }
}

TEST(TrackerInput, EmptyFrameIsLostWithMessage) {
    Tracker t;
    const MotionFrame f = t.track(cv::Mat(), 3, 0.1);
    expectAllLost(f);
    EXPECT_EQ(f.frameIndex, 3);
    EXPECT_NE(t.inputMessage().find("empty frame"), std::string::npos);
}

TEST(TrackerInput, TinyFrameIsLost) {
    Tracker t;
    expectAllLost(t.track(cv::Mat(4, 4, CV_8UC3, cv::Scalar(120, 150, 205)), 0, 0));
    EXPECT_NE(t.inputMessage().find("too small"), std::string::npos);
}

TEST(TrackerInput, TwoChannelFrameIsLost) {
    Tracker t;
    expectAllLost(t.track(cv::Mat(64, 64, CV_8UC2, cv::Scalar(1, 2)), 0, 0));
    EXPECT_NE(t.inputMessage().find("channels"), std::string::npos);
}

TEST(TrackerInput, GreyFrameHasNoSkin) {
    Tracker t;
    cv::Mat grey;
    cv::cvtColor(test::drawScene({}), grey, cv::COLOR_BGR2GRAY);
    MotionFrame f;
    for (int i = 0; i < 3; ++i) f = t.track(grey, i, 0);
    EXPECT_EQ(f[PartId::RightHand].state, TrackState::Lost);
    EXPECT_EQ(f[PartId::LeftHand].state, TrackState::Lost);
    expectFinite(f);
    EXPECT_NE(t.inputMessage().find("grey"), std::string::npos);
}

TEST(TrackerInput, FourChannelFrameIsTracked) {
    Tracker t;
    cv::Mat bgra;
    cv::cvtColor(test::drawScene({}), bgra, cv::COLOR_BGR2BGRA);
    MotionFrame f;
    for (int i = 0; i < 5; ++i) f = t.track(bgra, i, 0);
    EXPECT_EQ(f[PartId::Face].state, TrackState::Tracking);
    EXPECT_EQ(f[PartId::RightHand].state, TrackState::Tracking);
}

TEST(TrackerInput, SixteenBitAndFloatFramesAreConverted) {
    Tracker t;
    cv::Mat img = test::drawScene({}), deep, flt;
    img.convertTo(deep, CV_16UC3, 257.0);
    img.convertTo(flt, CV_32FC3, 1.0 / 255.0);
    MotionFrame f;
    for (int i = 0; i < 4; ++i) f = t.track(i % 2 ? deep : flt, i, 0);
    EXPECT_EQ(f[PartId::RightHand].state, TrackState::Tracking);
}

TEST(TrackerInput, OddSizesNeverCrash) {
    Tracker t;
    for (cv::Size sz : {cv::Size(17, 13), cv::Size(16, 16), cv::Size(333, 211), cv::Size(1001, 17), cv::Size(19, 700)}) {
        test::DrawnScene s;
        const cv::Mat full = test::drawScene(s);
        cv::Mat img;
        cv::resize(full, img, sz);
        for (int i = 0; i < 3; ++i) expectFinite(t.track(img, i, 0));
    }
}

TEST(TrackerInput, NobodyInFrameIsLost) {
    Tracker t;
    MotionFrame f;
    for (int i = 0; i < 20; ++i) {
        cv::Mat noise(240, 320, CV_8UC3);
        cv::randu(noise, cv::Scalar(0, 0, 0), cv::Scalar(90, 255, 90));  // green-ish clutter, no skin chroma
        f = t.track(noise, i, 0);
    }
    expectAllLost(f);
}

TEST(TrackerInput, ResolutionChangeRestarts) {
    Tracker t;
    MotionFrame f;
    for (int i = 0; i < 5; ++i) f = t.track(test::drawScene({}), i, 0);
    const test::DrawnScene big = test::scaled({}, 2.0f);
    for (int i = 5; i < 12; ++i) f = t.track(test::drawScene(big), i, 0);
    EXPECT_EQ(f[PartId::RightHand].state, TrackState::Tracking);
    EXPECT_LT(std::hypot(f[PartId::RightHand].x - big.right.palm.x, f[PartId::RightHand].y - big.right.palm.y), 6.0f);
}

TEST(TrackerInput, ManualFaceSeed) {
    Tracker t;
    const test::DrawnScene s;
    const cv::Mat img = test::drawScene(s);
    EXPECT_FALSE(t.seedFace(cv::Mat(), {0, 0, 10, 10}));
    EXPECT_FALSE(t.seedFace(img, {-100, -100, 20, 20}));
    ASSERT_TRUE(t.seedFace(img, {140, 42, 40, 46}));
    MotionFrame f;
    for (int i = 0; i < 3; ++i) f = t.track(img, i, 0);
    EXPECT_EQ(f[PartId::Face].state, TrackState::Tracking);
    EXPECT_LT(std::hypot(f[PartId::Face].x - s.face.x, f[PartId::Face].y - s.face.y), 0.3f * s.faceRadius);
}

TEST(TrackerInput, MissingCascadeFallsBackWithMessage) {
    TrackerSettings st;
    st.faceCascadePath = "/nonexistent/cascade.xml";
    Tracker t(st);
    EXPECT_NE(t.faceDetectorMessage().find("/nonexistent/cascade.xml"), std::string::npos);
    MotionFrame f;
    for (int i = 0; i < 5; ++i) f = t.track(test::drawScene({}), i, 0);
    EXPECT_EQ(f[PartId::Face].state, TrackState::Tracking);  // found through the skin prior
}

}  // namespace
}  // namespace hd
