// The virtual person's pose maths and the picture-in-picture placement: pure, no GL.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/PictureInPicture.h"
#include "render/VirtualPerson.h"

namespace hd {
namespace {

AvatarPose restingPose() {
    AvatarPose p;
    p.right = {-3.0f, 3.5f, true, false};  // unmirrored camera: the right hand on the image's left
    p.left = {3.0f, 3.5f, true, false};
    return p;
}

TEST(AvatarSkeleton, ImageRightIsViewerRightAndImageDownIsDown) {
    AvatarPose p = restingPose();
    const AvatarSkeleton rest = avatarSkeleton(p);
    EXPECT_LT(rest.right.hand.x, 0.0f);
    EXPECT_GT(rest.left.hand.x, 0.0f);
    EXPECT_LT(rest.right.shoulder.x, 0.0f) << "unmirrored: the right shoulder is on the image's left";
    p.left.y = -4.0f;  // the hand on the image's right raised above the face
    const AvatarSkeleton raised = avatarSkeleton(p);
    EXPECT_GT(raised.left.hand.y, rest.left.hand.y + 0.5f);
    EXPECT_GT(raised.left.hand.y, raised.head.y) << "above the head";
    EXPECT_EQ(raised.right.hand, rest.right.hand) << "the other arm did not move";
}

TEST(AvatarSkeleton, HandsLandWhereThePoseSaysInBodyUnits) {
    VirtualPersonSettings s;
    s.metresPerFaceRadius = 0.1f;
    const AvatarSkeleton k = avatarSkeleton(restingPose(), s);
    EXPECT_NEAR(k.left.hand.x, 0.3f, 1e-5f);
    EXPECT_NEAR(k.left.hand.y, AvatarBody::kHeadCentreY - 0.35f, 1e-5f);
    EXPECT_GE(k.left.hand.z, 0.0f);
    EXPECT_LE(k.left.hand.z, AvatarBody::kMaxHandForward + 1e-6f);
    EXPECT_NEAR(k.head.x, 0.0f, 1e-6f);
    EXPECT_NEAR(k.head.y, AvatarBody::kHeadCentreY, 1e-6f);
}

TEST(AvatarSkeleton, BonesKeepTheirLengthWithinReachAndStretchBeyond) {
    AvatarPose p = restingPose();
    const AvatarSkeleton near = avatarSkeleton(p);
    EXPECT_NEAR(glm::length(near.left.elbow - near.left.shoulder), AvatarBody::kUpperArm, 1e-4f);
    EXPECT_NEAR(glm::length(near.left.hand - near.left.elbow), AvatarBody::kForearm, 1e-4f);
    EXPECT_LT(near.left.elbow.y, near.left.shoulder.y) << "the elbow hangs below the shoulder";
    p.left = {11.0f, 0.0f, true, false};  // far out to the side: beyond the arm's reach
    const AvatarSkeleton far = avatarSkeleton(p);
    EXPECT_NEAR(far.left.hand.x, 1.1f, 1e-5f) << "still drawn where the tracker put it";
    const glm::vec3 a = far.left.elbow - far.left.shoulder, b = far.left.hand - far.left.elbow;
    EXPECT_GT(glm::dot(glm::normalize(a), glm::normalize(b)), 0.999f) << "straight arm";
}

TEST(AvatarSkeleton, LostHandsHangAndBadNumbersAreHarmless) {
    AvatarPose p = restingPose();
    p.right.visible = false;
    p.left = {NAN, 2.0f, true, true};
    p.faceX = INFINITY;
    p.faceRollRad = NAN;
    const AvatarSkeleton k = avatarSkeleton(p);
    EXPECT_FALSE(k.right.visible);
    EXPECT_FALSE(k.left.visible) << "a non-finite position is a lost hand";
    EXPECT_LT(k.right.hand.y, k.right.shoulder.y - 0.5f);
    EXPECT_FLOAT_EQ(k.head.x, 0.0f);
    EXPECT_FLOAT_EQ(k.headRollRad, 0.0f);
    for (const glm::vec3 v : {k.right.elbow, k.right.hand, k.left.elbow, k.left.hand})
        EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

TEST(AvatarSkeleton, MirroredCameraSwapsTheShouldersNotTheHands) {
    AvatarPose p;
    p.mirrored = true;
    p.right = {3.0f, 3.0f, true, false};
    p.left = {-3.0f, 3.0f, true, false};
    const AvatarSkeleton k = avatarSkeleton(p);
    EXPECT_GT(k.right.shoulder.x, 0.0f);
    EXPECT_GT(k.right.hand.x, 0.0f);
    EXPECT_LT(k.left.shoulder.x, 0.0f);
}

TEST(AvatarRoot, StandsToTheCarsRightFacingTheEye) {
    // Car at the origin heading +Z (its right is -X); chase eye behind it.
    const glm::vec3 eye(0.0f, 2.8f, -6.2f);
    const glm::mat4 root = avatarRoot({0.0f, 0.55f, 0.0f}, 0.0f, VirtualPersonSettings{}.besideCarM, 0.55f, eye);
    const glm::vec3 feet(root * glm::vec4(0, 0, 0, 1));
    EXPECT_NEAR(feet.x, -2.4f, 1e-5f);
    EXPECT_NEAR(feet.y, 0.0f, 1e-5f);
    EXPECT_NEAR(feet.z, 1.0f, 1e-5f);
    const glm::vec3 front = glm::normalize(glm::vec3(root * glm::vec4(0, 0, 1, 0)));
    const glm::vec3 toEye = glm::normalize(glm::vec3(eye.x - feet.x, 0.0f, eye.z - feet.z));
    EXPECT_GT(glm::dot(front, toEye), 0.9999f);
    // Its +X (the image's right) is the viewer's right: the viewer looks along +Z, whose right is -X.
    const glm::vec3 right(root * glm::vec4(1, 0, 0, 0));
    EXPECT_LT(right.x, -0.9f);
    // Turned with the car: heading +X (yaw +90 deg), the car's right is world +Z.
    const glm::mat4 turned =
        avatarRoot({0.0f, 0.55f, 0.0f}, 1.5707963f, {-2.4f, 0.0f, 0.0f}, 0.55f, {-6.0f, 2.8f, 0.0f});
    const glm::vec3 p(turned * glm::vec4(0, 0, 0, 1));
    EXPECT_NEAR(p.x, 0.0f, 1e-4f);
    EXPECT_NEAR(p.z, 2.4f, 1e-4f);
}

TEST(PictureInPictureRect, TopRightAboutAQuarterWideAspectKept) {
    const PixelRect r = pictureInPictureRect({1280, 720}, 640, 480);
    EXPECT_NEAR(r.width, 0.28f * 1280.0f, 1.0f);
    EXPECT_NEAR(static_cast<float>(r.height) / static_cast<float>(r.width), 0.75f, 0.01f);
    EXPECT_GT(r.x + r.width, 1280 - 30);
    EXPECT_LE(r.x + r.width + pictureInPictureBorderPx({1280, 720}), 1280);
    EXPECT_LT(r.y, 30);
    EXPECT_GE(r.y, pictureInPictureBorderPx({1280, 720}));
    const PixelRect below = pictureInPictureRect({1280, 720}, 640, 480, 50.0f);
    EXPECT_EQ(below.y, r.y + 50);
    EXPECT_EQ(below.width, r.width);
}

TEST(PictureInPictureRect, ShrinksToFitAndRejectsNoArea) {
    const PixelRect tall = pictureInPictureRect({400, 100}, 100, 400);  // portrait picture, letterbox frame
    EXPECT_LE(tall.y + tall.height, 100);
    EXPECT_NEAR(static_cast<float>(tall.height) / static_cast<float>(tall.width), 4.0f, 0.2f);
    EXPECT_TRUE(pictureInPictureRect({0, 100}, 100, 100).empty());
    EXPECT_TRUE(pictureInPictureRect({100, 100}, 0, 100).empty());
    EXPECT_FALSE(pictureInPictureRect({100, 100}, 64, 48, NAN).empty());
}

}  // namespace
}  // namespace hd
