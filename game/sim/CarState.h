#pragma once
// CarState: what the rest of the program may know about the car after a simulation tick.
// Plain data, copied out of the simulation for the renderer, the HUD, telemetry and the network.
//
// World frame: right-handed, metres, +Y up, the ground is the XZ plane. The car's own frame has
// +Z forward, +X to the driver's left, +Y up (the glTF convention for a model's front).
// Yaw is the rotation about +Y that takes +Z to the car's forward direction: yaw 0 faces +Z,
// yaw +90 deg faces +X.

#include <array>
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace hd {

struct WheelState {
    glm::vec3 position{0.0f};         ///< wheel centre, world frame, metres
    glm::quat orientation{1, 0, 0, 0};///< wheel orientation (steer and spin included), world frame
    float steerRad = 0.0f;            ///< steer angle of this wheel, radians, + = left
    float spinRad = 0.0f;             ///< accumulated roll angle, radians
    float suspensionM = 0.0f;         ///< suspension length, metres
    bool onGround = false;            ///< the wheel's ray touches the ground

    /// Every field equal (floats compared with ==). Defaulted, so a field added later is compared too.
    bool operator==(const WheelState&) const = default;
};

struct CarState {
    std::uint64_t tick = 0;                 ///< simulation tick this state belongs to
    double timeS = 0.0;                     ///< simulated time, seconds (tick * dt)
    glm::vec3 position{0.0f};               ///< chassis centre of mass, world frame, metres
    glm::quat orientation{1, 0, 0, 0};      ///< chassis orientation, world frame
    glm::vec3 velocity{0.0f};               ///< linear velocity, m/s
    float yawRad = 0.0f;                    ///< heading, radians (see the frame comment above)
    float speedMps = 0.0f;                  ///< signed forward speed, m/s (< 0 when reversing)
    float steerRad = 0.0f;                  ///< front road-wheel angle now applied, radians, + = left
    float steerInput = 0.0f;                ///< the steer input actually applied, -1..1 (after rate limits)
    float throttle = 0.0f;                  ///< throttle actually applied, 0..1
    float brake = 0.0f;                     ///< brake actually applied, 0..1
    int gear = 0;                           ///< -1 reverse, 0 neutral, 1.. forward gears
    float engineRpm = 0.0f;                 ///< engine speed, rev/min
    std::array<WheelState, 4> wheels{};     ///< front-left, front-right, rear-left, rear-right

    /// Every field equal, wheels included (floats compared with ==: the determinism tests' check).
    /// Defaulted, so a field added later cannot escape it.
    bool operator==(const CarState&) const = default;
};

}  // namespace hd
