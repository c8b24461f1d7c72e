#include "render/Camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace hd {

CameraMode nextCameraMode(CameraMode m) {
    switch (m) {
        case CameraMode::Chase: return CameraMode::Cockpit;
        case CameraMode::Cockpit: return CameraMode::Orbit;
        case CameraMode::Orbit: return CameraMode::Chase;
    }
    return CameraMode::Chase;
}

const char* toString(CameraMode m) {
    switch (m) {
        case CameraMode::Chase: return "chase";
        case CameraMode::Cockpit: return "cockpit";
        case CameraMode::Orbit: return "orbit";
    }
    return "chase";
}

namespace {
// Forward unit vector for a yaw (CarState: yaw 0 faces +Z, +90 deg faces +X).
glm::vec3 forwardOf(float yaw) { return {std::sin(yaw), 0.0f, std::cos(yaw)}; }
float wrapPi(float a) {
    a = std::fmod(a + glm::pi<float>(), glm::two_pi<float>());
    if (a < 0.0f) a += glm::two_pi<float>();
    return a - glm::pi<float>();
}
}  // namespace

glm::vec3 ChaseCamera::desired(glm::vec3 car) const {
    return car - forwardOf(heading_) * s_.distanceM + glm::vec3(0.0f, s_.heightM, 0.0f);
}

void ChaseCamera::snap(glm::vec3 car, float yaw) {
    heading_ = std::isfinite(yaw) ? yaw : 0.0f;
    pos_ = desired(car);
    vel_ = glm::vec3(0.0f);
    target_ = car + forwardOf(heading_) * s_.lookAheadM + glm::vec3(0.0f, s_.lookHeightM, 0.0f);
    init_ = true;
}

void ChaseCamera::update(float dt, glm::vec3 car, float yaw) {
    if (!std::isfinite(dt) || !std::isfinite(yaw) || !std::isfinite(car.x + car.y + car.z)) return;
    if (!init_) {
        snap(car, yaw);
        return;
    }
    dt = std::clamp(dt, 0.0f, 0.5f);
    // The heading follows the car's yaw with first-order lag, taking the short way round.
    heading_ += wrapPi(yaw - heading_) * (1.0f - std::exp(-s_.headingRate * dt));
    heading_ = wrapPi(heading_);
    // Critically damped spring, closed form: x(t) = (x0 + (v0 + w x0) t) e^{-w t}.
    const float w = s_.stiffness;
    const glm::vec3 goal = desired(car);
    const glm::vec3 x0 = pos_ - goal;
    const float e = std::exp(-w * dt);
    const glm::vec3 temp = (vel_ + w * x0) * dt;
    vel_ = (vel_ - w * temp) * e;
    pos_ = goal + (x0 + temp) * e;
    // Never sink under the road when the car drops.
    pos_.y = std::max(pos_.y, car.y + 0.6f);
    target_ = car + forwardOf(heading_) * s_.lookAheadM + glm::vec3(0.0f, s_.lookHeightM, 0.0f);
}

CameraView ChaseCamera::view() const {
    CameraView v;
    v.eye = pos_;
    v.target = target_;
    v.fovYRad = s_.fovYRad;
    return v;
}

CameraView cockpitView(const CarState& car, glm::vec3 eyeInCar) {
    CameraView v;
    const glm::mat3 r = glm::mat3_cast(car.orientation);
    v.eye = car.position + r * eyeInCar;
    v.target = v.eye + r * glm::vec3(0.0f, -0.08f, 1.0f);
    v.up = r * glm::vec3(0.0f, 1.0f, 0.0f);
    v.fovYRad = 1.15f;
    v.nearM = 0.05f;
    return v;
}

CameraView OrbitCamera::view() const {
    CameraView v;
    const float c = std::cos(pitchRad);
    v.eye = target + distanceM * glm::vec3(c * std::sin(yawRad), std::sin(pitchRad), c * std::cos(yawRad));
    v.target = target;
    v.fovYRad = fovYRad;
    v.nearM = std::max(0.05f, distanceM * 0.01f);
    v.farM = std::max(2000.0f, distanceM * 10.0f);
    return v;
}

}  // namespace hd
