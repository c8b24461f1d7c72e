// The whole tracking view headless: a drawn camera picture of a driver with the gesture overlay on it,
// shown as the picture-in-picture, and the virtual person posed from the same motion frame, in the
// chase and the cockpit camera. Writes tracking_view_*.png to $HANDDRIVE_TEST_OUT for a look.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <glm/gtc/quaternion.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "app/DriveSession.h"
#include "app/GestureDrive.h"
#include "app/GestureOverlay.h"
#include "app/TrackingViews.h"
#include "render/EglContext.h"
#include "render/GameScene.h"
#include "render/ImageIo.h"

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;

/// What a webcam might see, unmirrored: a driver at a desk, right hand on the (imaginary) wheel on
/// the image's left, left hand raised into the Forward band on the image's right.
struct DrawnDriver {
    cv::Mat bgr{480, 640, CV_8UC3, cv::Scalar(120, 128, 140)};
    MotionFrame motion;
    GestureView view;
};

DrawnDriver drawnDriver() {
    DrawnDriver d;
    const cv::Scalar skin(120, 160, 215), shirt(150, 90, 40);
    const cv::Point face(320, 140), rightHand(204, 327), leftHand(470, 205);
    cv::rectangle(d.bgr, cv::Rect(0, 400, 640, 80), cv::Scalar(60, 80, 100), cv::FILLED);  // desk
    cv::rectangle(d.bgr, cv::Rect(225, 215, 190, 200), shirt, cv::FILLED);
    cv::line(d.bgr, {240, 230}, {175, 360}, shirt, 40);
    cv::line(d.bgr, {175, 360}, rightHand, skin, 30);
    cv::line(d.bgr, {400, 230}, {455, 330}, shirt, 40);
    cv::line(d.bgr, {455, 330}, leftHand, skin, 30);
    cv::circle(d.bgr, rightHand, 28, skin, cv::FILLED);
    cv::circle(d.bgr, leftHand, 24, skin, cv::FILLED);
    cv::ellipse(d.bgr, face, cv::Size(44, 57), -8.0, 0, 360, skin, cv::FILLED);

    d.motion.frameIndex = 42;
    d.motion[PartId::Face] = {PartId::Face, TrackState::Tracking, 320.0f, 140.0f, 50.0f, 1.0f,
                              0.9f,         HandShape::Unknown,   8.0f};
    d.motion[PartId::RightHand] = {
        PartId::RightHand, TrackState::Tracking, 204.0f, 327.0f, 28.0f, 1.0f, 0.9f, HandShape::Open, 0.0f};
    d.motion[PartId::LeftHand] = {
        PartId::LeftHand, TrackState::Tracking, 470.0f, 205.0f, 24.0f, 1.0f, 0.9f, HandShape::Fist, 0.0f};
    d.motion.chains[0] = {{190.0f, 350.0f, 16.0f}, {178.0f, 372.0f, 16.0f}};
    d.motion.chains[1] = {{462.0f, 255.0f, 15.0f}, {457.0f, 300.0f, 15.0f}};

    GestureView& v = d.view;
    v.hasBody = true;
    v.faceX = 320.0f;
    v.faceY = 140.0f;
    v.faceRadiusPx = 50.0f;
    v.hubX = 290.0f;
    v.hubY = 300.0f;
    v.wheelRadiusPx = 90.0f;
    v.restAngleRad = 3.14159265f;
    v.wheelAngleRad = 0.3f;
    v.steer = 0.25f;
    v.zoneBorderYPx = {230.0f, 290.0f, 350.0f};
    v.bandX = 470.0f;
    v.bandHalfWidthPx = 45.0f;
    v.zone = PedalZone::Forward;
    v.pedalDepth = 0.4f;
    drawGestureOverlay(d.bgr, d.motion, d.view);
    return d;
}

/// The app's conversion (TrackingViews.h): image pixels about the gesture module's body reference.
AvatarPose poseOf(const MotionFrame& motion, const GestureView& view) { return avatarPoseOf(motion, view, false); }
AvatarPose poseOf(const DrawnDriver& d) { return poseOf(d.motion, d.view); }

TEST(TrackingView, PictureInPictureAndVirtualPersonInOneFrame) {
    constexpr int kW = 960, kH = 540;
    auto ctx = EglContext::create(kW, kH);
    ASSERT_TRUE(ctx) << ctx.error();
    GameSceneSettings s;
    s.dataDir = kSource;
    auto scene = GameScene::create(s);
    ASSERT_TRUE(scene) << scene.error();
    const DrawnDriver d = drawnDriver();
    const ImageView picture{d.bgr.cols, d.bgr.rows, d.bgr.data, PixelOrder::Bgr, d.motion.frameIndex};
    const AvatarPose pose = poseOf(d);
    const SceneOverlays overlays{&picture, &pose};
    CarState car;
    car.position = {0.0f, 0.55f, 0.0f};
    car.orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    car.steerInput = d.view.steer;
    HudData hud;
    hud.speedKmh = 42.0f;
    hud.zone = d.view.zone;
    hud.steer = d.view.steer;
    hud.gear = 2;
    const char* out = std::getenv("HANDDRIVE_TEST_OUT");
    for (CameraMode mode : {CameraMode::Chase, CameraMode::Cockpit}) {
        (*scene)->setCamera(mode);
        (*scene)->snapCamera(car);
        (*scene)->render(car, {kW, kH}, (*ctx)->targetFramebuffer(), &hud, 1.0f / 30.0f);
        const ImageData bare = (*ctx)->readPixels();
        (*scene)->render(car, {kW, kH}, (*ctx)->targetFramebuffer(), &hud, 1.0f / 30.0f, &overlays);
        const ImageData img = (*ctx)->readPixels();
        if (out)
            (void)writePng(img, std::filesystem::path(out) / (std::string("tracking_view_") + toString(mode) + ".png"));
        // The picture sits in the top-right corner: its mean colour there is the drawn picture's.
        const PixelRect r = pictureInPictureRect({kW, kH}, 640, 480, hudTopRightPanelBottomPx({kW, kH}));
        const cv::Scalar m = cv::mean(d.bgr);
        const glm::vec3 shown =
            meanColor(img, static_cast<float>(r.x) / kW, static_cast<float>(r.y) / kH,
                      static_cast<float>(r.x + r.width) / kW, static_cast<float>(r.y + r.height) / kH);
        EXPECT_NEAR(shown.r, m[2] / 255.0, 0.03) << toString(mode);
        EXPECT_NEAR(shown.g, m[1] / 255.0, 0.03) << toString(mode);
        EXPECT_NEAR(shown.b, m[0] / 255.0, 0.03) << toString(mode);
        // The figure is drawn where its chest projects, in the right half, clear of the picture; the
        // left third of the frame is unchanged.
        const CameraView view = (*scene)->currentView(car);
        const glm::vec4 c = view.projection(static_cast<float>(kW) / kH) * view.view() *
                            ((*scene)->avatarRoot(car, view) * glm::vec4(0.0f, 1.2f, 0.0f, 1.0f));
        const glm::vec2 chest((c.x / c.w * 0.5f + 0.5f) * kW, (0.5f - c.y / c.w * 0.5f) * kH);
        EXPECT_GT(chest.x, 0.5f * kW) << toString(mode);
        EXPECT_FALSE(chest.x >= static_cast<float>(r.x) && chest.y <= static_cast<float>(r.y + r.height))
            << "hidden by the picture";
        const float x0 = (chest.x - 2) / kW, y0 = (chest.y - 2) / kH, x1 = (chest.x + 2) / kW, y1 = (chest.y + 2) / kH;
        EXPECT_GT(glm::length(meanColor(bare, x0, y0, x1, y1) - meanColor(img, x0, y0, x1, y1)), 0.1f)
            << toString(mode);
        EXPECT_LT(glm::length(meanColor(bare, 0.0f, 0.0f, 0.33f, 0.6f) - meanColor(img, 0.0f, 0.0f, 0.33f, 0.6f)),
                  0.002f)
            << toString(mode);
    }
}

TEST(TrackingView, DemoDriverThroughTheTrackerAndTheGestures) {
    // The real pipeline: the synthetic person (demo input) drives for 4 s on the default circuit;
    // the last frame, what the tracker saw in it and what the gestures made of it are drawn.
    DriveOptions o;
    o.dataDir = kSource;
    o.durationS = 10.0;
    auto session = DriveSession::create(o);
    ASSERT_TRUE(session) << session.error();
    GestureSourceSettings gs;
    gs.demo.durationS = 10.0;
    auto source = GestureSource::open(InputSpec{}, (*session)->simulation(), gs);
    ASSERT_TRUE(source) << source.error();
    GestureDrive hands(std::move(*source), GestureDriveSettings{});
    while ((*session)->simulation().time() < 4.0) {
        const auto c = hands.controlsFor((*session)->simulation());
        ASSERT_TRUE(c) << hands.endMessage();
        (*session)->step(*c);
    }
    ASSERT_NE(hands.lastFrame(), nullptr);
    TrackedFrame frame = *hands.lastFrame();
    const GestureView& view = hands.gestures().view();
    ASSERT_TRUE(view.hasBody);
    drawGestureOverlay(frame.image, frame.motion, view);
    const AvatarPose pose = poseOf(frame.motion, view);
    EXPECT_TRUE(pose.right.visible && pose.left.visible);

    constexpr int kW = 960, kH = 540;
    auto ctx = EglContext::create(kW, kH);
    ASSERT_TRUE(ctx) << ctx.error();
    GameSceneSettings s;
    s.dataDir = kSource;
    s.trackModel = kSource / "assets/models/track_default.glb";
    auto scene = GameScene::create(s);
    ASSERT_TRUE(scene) << scene.error();
    const ImageView picture{frame.image.cols, frame.image.rows, frame.image.data, PixelOrder::Bgr,
                            frame.motion.frameIndex};
    const SceneOverlays overlays{&picture, &pose};
    const CarState car = (*session)->simulation().car();
    HudData hud;
    hud.speedKmh = car.speedMps * 3.6f;
    hud.zone = view.zone;
    hud.steer = view.steer;
    (*scene)->snapCamera(car);
    (*scene)->render(car, {kW, kH}, (*ctx)->targetFramebuffer(), &hud, 1.0f / 30.0f, &overlays);
    const ImageData img = (*ctx)->readPixels();
    if (const char* out = std::getenv("HANDDRIVE_TEST_OUT"))
        (void)writePng(img, std::filesystem::path(out) / "tracking_view_demo.png");
    const PixelRect r =
        pictureInPictureRect({kW, kH}, frame.image.cols, frame.image.rows, hudTopRightPanelBottomPx({kW, kH}));
    const cv::Scalar m = cv::mean(frame.image);
    const glm::vec3 shown = meanColor(img, static_cast<float>(r.x) / kW, static_cast<float>(r.y) / kH,
                                      static_cast<float>(r.x + r.width) / kW, static_cast<float>(r.y + r.height) / kH);
    EXPECT_NEAR(shown.r, m[2] / 255.0, 0.03);
    EXPECT_NEAR(shown.b, m[0] / 255.0, 0.03);
}

}  // namespace
}  // namespace hd
