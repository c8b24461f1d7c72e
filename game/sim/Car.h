#pragma once
// Car: the Bullet btRaycastVehicle wrapper. It turns applied pedals and steering into Bullet wheel
// forces (drive, brakes with ABS, rolling resistance, per-surface grip), adds aerodynamic drag, and
// reads the chassis and wheels back into a CarState. Owned by Simulation; lives in its Bullet world.

#include <array>
#include <memory>
#include <span>

#include "sim/CarSettings.h"
#include "sim/CarState.h"
#include "sim/PedalLogic.h"
#include "sim/Powertrain.h"
#include "sim/Surface.h"

class btCollisionObject;
class btDiscreteDynamicsWorld;
class btRigidBody;

namespace hd {

/// A pose on the ground: where the car's contact patches rest.
struct GroundPose {
    glm::vec3 position{0.0f};   ///< point on the ground under the car's centre of mass, m
    float yawRad = 0.0f;        ///< heading (CarState.h convention)
    float rollRad = 0.0f;       ///< ground cross-slope, radians, + = left side lower
};

class Car {
public:
    /// Group bit of the collision objects the wheels stand on, and of the barriers.
    static constexpr int kGroundGroup = 2;    // btBroadphaseProxy::StaticFilter
    static constexpr int kBarrierGroup = 64;  // a user group

    Car(btDiscreteDynamicsWorld& world, const CarSettings& settings, const GroundPose& pose);
    ~Car();
    Car(const Car&) = delete;
    Car& operator=(const Car&) = delete;

    /// Sets every wheel and body force for the next Bullet step. controls sanitized; surfaces FL, FR, RL, RR.
    void prepareStep(const Controls& controls, const std::array<Surface, 4>& surfaces, float dtS);
    /// Reads the state after the Bullet step.
    CarState readState(std::uint64_t tick, double timeS) const;
    /// Back to a pose, at rest, drivetrain and pedal logic reset.
    void place(const GroundPose& pose);

    /// Wheel contact points (world) from the last step, FL, FR, RL, RR; the hub position when airborne.
    std::array<glm::vec3, 4> contactPoints() const;
    const btRigidBody* body() const;
    /// The ground objects the wheel rays may hit this tick (the pieces of track near the car); empty =
    /// query the whole world.
    void setGroundCandidates(std::span<const btCollisionObject* const> objects);

private:
    struct Bullet;
    const CarSettings& s_;
    btDiscreteDynamicsWorld& world_;
    std::unique_ptr<Bullet> bt_;
    Powertrain powertrain_;
    PedalLogic pedals_;
    PowertrainOutput lastDrive_{};
    AppliedPedals lastPedals_{};
    float steerInput_ = 0.0f;
};

}  // namespace hd
