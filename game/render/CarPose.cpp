#include "render/CarPose.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hd {

CarState interpolate(const CarState& a, const CarState& b, float alpha) {
    if (!std::isfinite(alpha)) alpha = 1.0f;
    const float t = std::clamp(alpha, 0.0f, 1.0f);
    CarState s = b;
    s.timeS = a.timeS + (b.timeS - a.timeS) * static_cast<double>(t);
    s.position = glm::mix(a.position, b.position, t);
    s.orientation = glm::slerp(a.orientation, b.orientation, t);
    s.velocity = glm::mix(a.velocity, b.velocity, t);
    s.speedMps = a.speedMps + (b.speedMps - a.speedMps) * t;
    s.steerRad = a.steerRad + (b.steerRad - a.steerRad) * t;
    s.steerInput = a.steerInput + (b.steerInput - a.steerInput) * t;
    // Yaw interpolated the short way round.
    float dy = std::remainder(b.yawRad - a.yawRad, 6.2831853f);
    s.yawRad = a.yawRad + dy * t;
    for (std::size_t i = 0; i < s.wheels.size(); ++i) {
        const auto& wa = a.wheels[i];
        const auto& wb = b.wheels[i];
        auto& w = s.wheels[i];
        w.position = glm::mix(wa.position, wb.position, t);
        w.orientation = glm::slerp(wa.orientation, wb.orientation, t);
        w.steerRad = wa.steerRad + (wb.steerRad - wa.steerRad) * t;
        w.spinRad = wa.spinRad + (wb.spinRad - wa.spinRad) * t;
        w.suspensionM = wa.suspensionM + (wb.suspensionM - wa.suspensionM) * t;
    }
    return s;
}

float steeringWheelAngle(float steerInput) {
    if (!std::isfinite(steerInput)) return 0.0f;
    return std::clamp(steerInput, -1.0f, 1.0f) * 2.4f;
}

CarPoser::CarPoser(const GpuModel& model) : model_(model), defaults_(model.defaultLocals()) {
    for (std::size_t i = 0; i < kWheelNodes.size(); ++i) wheels_[i] = model.findNode(kWheelNodes[i]);
    steering_ = model.findNode(kSteeringWheelNode);
}

bool CarPoser::complete() const {
    return steering_ >= 0 && std::all_of(wheels_.begin(), wheels_.end(), [](int w) { return w >= 0; });
}

glm::mat4 CarPoser::root(const CarState& s) const {
    return glm::translate(glm::mat4(1.0f), s.position) * glm::mat4_cast(s.orientation);
}

void CarPoser::pose(const CarState& s, std::vector<glm::mat4>& locals) const {
    locals = defaults_;
    const auto& nodes = model_.nodes();
    const glm::mat4 inv = glm::inverse(root(s));
    for (std::size_t i = 0; i < wheels_.size(); ++i) {
        const int n = wheels_[i];
        if (n < 0) continue;
        const Node& node = nodes[static_cast<std::size_t>(n)];
        const auto& w = s.wheels[i];
        glm::vec3 t = node.translation;
        // Use the simulation's wheel centre (suspension travel included) when it reports one; the
        // wheel nodes are children of the root, so car-frame coordinates are their local frame.
        if (glm::length(w.position) > 0.0f && node.parent >= 0 && nodes[static_cast<std::size_t>(node.parent)].parent < 0) {
            const glm::vec3 local = glm::vec3(inv * glm::vec4(w.position, 1.0f));
            if (std::isfinite(local.x + local.y + local.z) && glm::length(local - t) < 0.5f) t = local;
        }
        const float spin = std::isfinite(w.spinRad) ? std::fmod(w.spinRad, 6.2831853f) : 0.0f;
        const float steer = std::isfinite(w.steerRad) ? w.steerRad : 0.0f;
        locals[static_cast<std::size_t>(n)] = glm::translate(glm::mat4(1.0f), t) *
                                              glm::rotate(glm::mat4(1.0f), steer, glm::vec3(0, 1, 0)) *
                                              glm::mat4_cast(node.rotation) *
                                              glm::rotate(glm::mat4(1.0f), spin, glm::vec3(1, 0, 0)) *
                                              glm::scale(glm::mat4(1.0f), node.scale);
    }
    if (steering_ >= 0) {
        const auto i = static_cast<std::size_t>(steering_);
        locals[i] = defaults_[i] * glm::rotate(glm::mat4(1.0f), steeringWheelAngle(s.steerInput), glm::vec3(0, 0, 1));
    }
}

}  // namespace hd
