#pragma once
// Camera rigs: chase (spring-damped behind the car, the default, as in the paper), cockpit (driver's
// eye, the steering wheel in view), orbit (around a point, for `handdrive view` and replays).
// Pure math on glm, pushed time; unit-tested without GL.

#include <glm/vec3.hpp>

#include "render/Renderer.h"
#include "sim/CarState.h"

namespace hd {

enum class CameraMode { Chase, Cockpit, Orbit };
/// Chase -> Cockpit -> Orbit -> Chase (the C key).
CameraMode nextCameraMode(CameraMode mode);
const char* toString(CameraMode mode);

struct ChaseSettings {
    float distanceM = 6.2f;       ///< behind the car
    float heightM = 2.3f;         ///< above the car's origin
    float lookAheadM = 3.0f;      ///< the camera looks at a point this far ahead of the car
    float lookHeightM = 0.9f;
    float stiffness = 6.0f;       ///< spring angular frequency, 1/s (critically damped)
    float headingRate = 4.0f;     ///< how fast the camera swings behind the car, 1/s
    float fovYRad = 1.05f;
};

/// A critically damped spring following a target position behind the car. Exact integration,
/// stable for any dt, so a slow frame never makes it overshoot.
class ChaseCamera {
public:
    explicit ChaseCamera(ChaseSettings s = {}) : s_(s) {}
    /// Advances by dtS seconds towards the car's pose (position, yaw in radians as in CarState).
    void update(float dtS, glm::vec3 carPosition, float carYawRad);
    /// Jumps to the rest position (after a reset or at start).
    void snap(glm::vec3 carPosition, float carYawRad);
    CameraView view() const;
    glm::vec3 position() const { return pos_; }

private:
    glm::vec3 desired(glm::vec3 carPosition) const;
    ChaseSettings s_;
    bool init_ = false;
    float heading_ = 0.0f;
    glm::vec3 pos_{0.0f}, vel_{0.0f}, target_{0.0f};
};

/// Driver's eye in the car frame (+Z forward, +X driver's left, +Y up), following the chassis rigidly.
CameraView cockpitView(const CarState& car, glm::vec3 eyeInCar = {0.37f, 0.68f, -0.3f});

struct OrbitCamera {
    glm::vec3 target{0.0f};
    float distanceM = 8.0f;
    float yawRad = 2.4f;     ///< around +Y; 0 looks from +Z towards the target
    float pitchRad = 0.32f;  ///< above the horizon
    float fovYRad = 0.9f;
    CameraView view() const;
};

}  // namespace hd
