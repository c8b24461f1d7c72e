#pragma once
// CarPose: how a CarState drives the car model's nodes, and render interpolation between the last
// two fixed simulation steps.
//
// The car asset (tools/assets/GenerateCar.cpp) has named nodes: "wheel_fl", "wheel_fr", "wheel_rl",
// "wheel_rr" (axle along the node's X, rolling about +X) and "steering_wheel" (turning about its
// local Z, the column). Any glTF with those names can be used as the car; missing nodes stay still.

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>

#include "render/GpuModel.h"
#include "sim/CarState.h"

namespace hd {

/// State between `previous` (alpha 0) and `current` (alpha 1): positions lerped, orientations
/// slerped, wheel spin and steer blended. alpha is clamped to 0..1. The tick and discrete fields
/// come from `current`.
CarState interpolate(const CarState& previous, const CarState& current, float alpha);

/// Steering-wheel rotation for a steer input (-1..1): 2.4 rad (about 135 deg) at full lock, + = right.
float steeringWheelAngle(float steerInput);

class CarPoser {
public:
    static constexpr std::array<const char*, 4> kWheelNodes = {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};
    static constexpr const char* kSteeringWheelNode = "steering_wheel";

    explicit CarPoser(const GpuModel& model);
    /// True if the model has all four wheels and the steering wheel.
    bool complete() const;
    /// Model-to-world transform of the whole car for state `s` (its origin is the chassis origin).
    glm::mat4 root(const CarState& s) const;
    /// Fills `locals` with node-local transforms: wheels spun/steered (at the simulation's wheel
    /// positions if it reports them), steering wheel turned by s.steerInput.
    void pose(const CarState& s, std::vector<glm::mat4>& locals) const;

private:
    const GpuModel& model_;
    std::array<int, 4> wheels_{-1, -1, -1, -1};
    int steering_ = -1;
    std::vector<glm::mat4> defaults_;
};

}  // namespace hd
