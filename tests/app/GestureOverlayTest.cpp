// drawGestureOverlay on a blank picture: the wheel and the lit pedal band are drawn where the
// GestureView says, and nothing is drawn elsewhere.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "app/GestureOverlay.h"

namespace hd {
namespace {

constexpr float kHubX = 220.0f, kHubY = 300.0f, kRimR = 90.0f;

GestureView view() {
    GestureView v;
    v.hasBody = true;
    v.faceX = 320.0f;
    v.faceY = 120.0f;
    v.faceRadiusPx = 45.0f;
    v.hubX = kHubX;
    v.hubY = kHubY;
    v.wheelRadiusPx = kRimR;
    v.restAngleRad = 3.14159265f;  // unmirrored camera: the steering hand rests on the rim's image-left side
    v.wheelAngleRad = 0.0f;
    v.zoneBorderYPx = {200.0f, 260.0f, 320.0f};
    v.bandX = 500.0f;
    v.bandHalfWidthPx = 40.0f;
    v.zone = PedalZone::Brake;
    return v;
}

/// Brightest channel sum in the 5 x 5 pixels around (x, y).
int brightness(const cv::Mat& img, float x, float y) {
    int best = 0;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
            if (px < 0 || py < 0 || px >= img.cols || py >= img.rows) continue;
            const cv::Vec3b p = img.at<cv::Vec3b>(py, px);
            best = std::max(best, p[0] + p[1] + p[2]);
        }
    return best;
}

TEST(GestureOverlay, RimAndHubWhereTheViewPutsThem) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img, MotionFrame{}, view());
    for (float a : {0.0f, 0.8f, 1.57f, 2.5f, -1.57f, -0.6f})
        EXPECT_GT(brightness(img, kHubX + kRimR * std::cos(a), kHubY + kRimR * std::sin(a)), 400)
            << "rim at angle " << a;
    const cv::Vec3b hub = img.at<cv::Vec3b>(static_cast<int>(kHubY), static_cast<int>(kHubX));
    EXPECT_GT(hub[2], 200);  // the spoke's yellow: red and green high, blue low
    EXPECT_GT(hub[1], 150);
    EXPECT_LT(hub[0], 60);
    // Inside the rim, away from the spoke, and outside it: untouched.
    EXPECT_EQ(brightness(img, kHubX, kHubY - 0.5f * kRimR), 0);
    EXPECT_EQ(brightness(img, kHubX, kHubY + 1.4f * kRimR), 0);
    EXPECT_EQ(brightness(img, 600.0f, 60.0f), 0);
}

TEST(GestureOverlay, SpokeTurnsDownTheRimWhenSteeringRight) {
    GestureView v = view();
    v.wheelAngleRad = 0.6f;
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img, MotionFrame{}, v);
    // Resting at the image's left (angle pi), turning right takes the hand down: to pi - 0.6 (y down).
    const float a = 3.14159265f - 0.6f;
    const cv::Vec3b mid = img.at<cv::Vec3b>(static_cast<int>(std::lround(kHubY + 0.6f * kRimR * std::sin(a))),
                                            static_cast<int>(std::lround(kHubX + 0.6f * kRimR * std::cos(a))));
    EXPECT_GT(mid[2], 200);
    EXPECT_LT(mid[0], 60);
    // Not up the rim.
    const float wrong = 3.14159265f + 0.6f;
    EXPECT_LT(brightness(img, kHubX + 0.6f * kRimR * std::cos(wrong), kHubY + 0.6f * kRimR * std::sin(wrong)), 100);
}

TEST(GestureOverlay, CurrentZoneBandIsLitOthersDim) {
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img, MotionFrame{}, view());
    // Interior points of each band (right of the letter): Forward above 200, Neutral 200-260,
    // Brake 260-320 (lit), Reverse below 320.
    const cv::Vec3b forward = img.at<cv::Vec3b>(180, 520), neutral = img.at<cv::Vec3b>(230, 520);
    const cv::Vec3b brake = img.at<cv::Vec3b>(290, 520), reverse = img.at<cv::Vec3b>(340, 520);
    EXPECT_GT(brake[2], 100) << "lit brake band: strong red";
    EXPECT_GT(brake[2], 2 * brake[1]);
    for (const cv::Vec3b& dim : {forward, neutral, reverse})
        EXPECT_LT(dim[0] + dim[1] + dim[2], 100) << "unlit bands stay dim";
    EXPECT_GT(neutral[1] + neutral[2], 20) << "but are drawn";
    // Left and right of the bands, and above/below the outer bands: nothing.
    EXPECT_EQ(brightness(img, 440.0f, 290.0f), 0);
    EXPECT_EQ(brightness(img, 560.0f, 290.0f), 0);
    EXPECT_EQ(brightness(img, 500.0f, 100.0f), 0);
    EXPECT_EQ(brightness(img, 500.0f, 420.0f), 0);
    // Another zone moves the light.
    GestureView v = view();
    v.zone = PedalZone::Forward;
    cv::Mat img2(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img2, MotionFrame{}, v);
    EXPECT_GT(img2.at<cv::Vec3b>(180, 520)[1], 100) << "lit forward band: strong green";
    EXPECT_LT(img2.at<cv::Vec3b>(290, 520)[2], 60);
}

TEST(GestureOverlay, MissingHandsAreLabelledAndTrackedPartsDrawn) {
    GestureView v = view();
    MotionFrame m;
    m[PartId::RightHand] = {
        PartId::RightHand, TrackState::Tracking, 130.0f, 300.0f, 25.0f, 1.0f, 0.9f, HandShape::Open, 0.0f};
    cv::Mat plain(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(plain, m, v);
    EXPECT_GT(brightness(plain, 130.0f + 25.0f, 300.0f), 100) << "the tracker's circle around the right hand";
    const cv::Rect labels(0, 0, 260, 60);
    EXPECT_EQ(cv::countNonZero(cv::Mat(plain(labels)).reshape(1)), 0);
    v.rightMissing = v.leftMissing = true;
    cv::Mat warned(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(warned, m, v);
    std::vector<cv::Mat> ch;
    cv::split(warned(labels), ch);
    EXPECT_GT(cv::countNonZero(ch[2] > 200), 50) << "red text, top left";
    EXPECT_GT(cv::countNonZero(warned(cv::Rect(0, 36, 260, 24)).reshape(1)), 50) << "a second line for the left hand";
}

TEST(GestureOverlay, NoBodyOrBadNumbersOrWrongImageAreHarmless) {
    GestureView v = view();
    v.hasBody = false;
    cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img, MotionFrame{}, v);
    EXPECT_EQ(brightness(img, kHubX + kRimR, kHubY), 0) << "no wheel without a body reference";
    v = view();
    v.hubX = NAN;
    v.zoneBorderYPx = {300.0f, 200.0f, 100.0f};  // not top to bottom
    cv::Mat img2(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    drawGestureOverlay(img2, MotionFrame{}, v);
    EXPECT_EQ(cv::countNonZero(img2.reshape(1)), 0);
    cv::Mat grey(48, 64, CV_8UC1, cv::Scalar(0));
    drawGestureOverlay(grey, MotionFrame{}, view());
    EXPECT_EQ(cv::countNonZero(grey), 0);
    cv::Mat empty;
    drawGestureOverlay(empty, MotionFrame{}, view());
}

}  // namespace
}  // namespace hd
