#include "render/Camera.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(Camera, CycleVisitsAllModes) {
    EXPECT_EQ(nextCameraMode(CameraMode::Chase), CameraMode::Cockpit);
    EXPECT_EQ(nextCameraMode(CameraMode::Cockpit), CameraMode::Orbit);
    EXPECT_EQ(nextCameraMode(CameraMode::Orbit), CameraMode::Chase);
}

TEST(ChaseCamera, SitsBehindAndAboveTheCar) {
    ChaseCamera cam;
    cam.snap(glm::vec3(0.0f), 0.0f);  // car faces +Z
    const CameraView v = cam.view();
    EXPECT_LT(v.eye.z, -3.0f);
    EXPECT_GT(v.eye.y, 1.0f);
    EXPECT_GT(v.target.z, 0.0f);
    cam.snap(glm::vec3(0.0f), 1.5707963f);  // faces +X: camera on -X
    EXPECT_LT(cam.view().eye.x, -3.0f);
}

TEST(ChaseCamera, SpringFollowsWithoutOvershootAndSettles) {
    ChaseCamera cam;
    cam.snap(glm::vec3(0.0f), 0.0f);
    const float z0 = cam.position().z;
    // The car jumps 10 m forward; the camera follows, lags at first, never passes its goal.
    const glm::vec3 car(0.0f, 0.0f, 10.0f);
    cam.update(1.0f / 60.0f, car, 0.0f);
    const float goalZ = z0 + 10.0f;
    EXPECT_LT(cam.position().z, goalZ - 5.0f);
    float prev = cam.position().z;
    for (int i = 0; i < 600; ++i) {
        cam.update(1.0f / 60.0f, car, 0.0f);
        EXPECT_LE(cam.position().z, goalZ + 1e-4f);
        EXPECT_GE(cam.position().z, prev - 1e-5f);
        prev = cam.position().z;
    }
    EXPECT_NEAR(cam.position().z, goalZ, 1e-3f);
}

TEST(ChaseCamera, FrameRateIndependent) {
    ChaseCamera a, b;
    a.snap(glm::vec3(0.0f), 0.0f);
    b.snap(glm::vec3(0.0f), 0.0f);
    const glm::vec3 car(3.0f, 0.0f, 5.0f);
    for (int i = 0; i < 30; ++i) a.update(1.0f / 30.0f, car, 0.3f);
    for (int i = 0; i < 144; ++i) b.update(1.0f / 144.0f, car, 0.3f);
    EXPECT_NEAR(glm::length(a.position() - b.position()), 0.0f, 0.05f);
}

TEST(ChaseCamera, IgnoresNonFiniteInput) {
    ChaseCamera cam;
    cam.snap(glm::vec3(0.0f), 0.0f);
    const glm::vec3 before = cam.position();
    cam.update(NAN, glm::vec3(1.0f), 0.0f);
    cam.update(0.1f, glm::vec3(NAN), 0.0f);
    EXPECT_EQ(cam.position(), before);
}

TEST(Camera, CockpitLooksForwardFromInsideTheCar) {
    CarState car;
    car.position = {10.0f, 0.55f, 0.0f};
    car.orientation = glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0));  // facing +X
    const CameraView v = cockpitView(car);
    EXPECT_NEAR(glm::length(v.eye - car.position), glm::length(glm::vec3(0.37f, 0.68f, -0.3f)), 1e-4f);
    EXPECT_GT(v.target.x - v.eye.x, 0.9f);
}

TEST(Camera, OrbitKeepsItsDistance) {
    OrbitCamera o;
    o.target = {1.0f, 2.0f, 3.0f};
    o.distanceM = 7.0f;
    for (float yaw = -4.0f; yaw < 4.0f; yaw += 0.7f) {
        o.yawRad = yaw;
        EXPECT_NEAR(glm::length(o.view().eye - o.target), 7.0f, 1e-4f);
    }
}

}  // namespace
}  // namespace hd
