#include "sim/Car.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Vehicle/btRaycastVehicle.h>
#include <LinearMath/btAabbUtil2.h>

namespace hd {

namespace {

constexpr float kG = 9.81f;

btVector3 toBt(const glm::vec3& v) { return {v.x, v.y, v.z}; }
glm::vec3 toGlm(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
glm::quat toGlm(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Wheels cast their rays only against the ground: never against the car's own body (the hard points
// sit inside it) nor against the barriers (a wall under a wheel is not a road). When the simulation
// names the ground pieces near the car, only those are tested, which skips Bullet's broadphase walk
// (a fifth of a step's cost on the circuit); otherwise the whole world is queried with a filter.
class GroundRaycaster final : public btVehicleRaycaster {
public:
    explicit GroundRaycaster(btDynamicsWorld& world) : world_(world) {}
    void* castRay(const btVector3& from, const btVector3& to, btVehicleRaycasterResult& result) override {
        btCollisionWorld::ClosestRayResultCallback cb(from, to);
        cb.m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
        cb.m_collisionFilterMask = Car::kGroundGroup;
        if (candidates.empty()) {
            world_.rayTest(from, to, cb);
        } else {
            btTransform a, b;
            a.setIdentity();
            b.setIdentity();
            a.setOrigin(from);
            b.setOrigin(to);
            // A piece whose bounding box the ray's own box misses cannot be hit: skipping it changes no
            // result (the broadphase box holds every triangle, with a margin) and saves a BVH query for
            // most of the three pieces on a straight.
            btVector3 lo = from, hi = from;
            lo.setMin(to);
            hi.setMax(to);
            for (const btCollisionObject* o : candidates) {
                const btBroadphaseProxy* box = o->getBroadphaseHandle();
                if (box != nullptr && !TestAabbAgainstAabb2(lo, hi, box->m_aabbMin, box->m_aabbMax)) continue;
                btCollisionWorld::rayTestSingle(a, b, const_cast<btCollisionObject*>(o), o->getCollisionShape(),
                                                o->getWorldTransform(), cb);
            }
        }
        if (!cb.hasHit()) return nullptr;
        result.m_hitPointInWorld = cb.m_hitPointWorld;
        result.m_hitNormalInWorld = cb.m_hitNormalWorld.normalized();
        result.m_distFraction = cb.m_closestHitFraction;
        return const_cast<btCollisionObject*>(cb.m_collisionObject);
    }

    std::vector<const btCollisionObject*> candidates;

private:
    btDynamicsWorld& world_;
};

// Static compression of every spring: with each corner tuned to the same ride frequency f, the
// deflection under its own share of the weight is g / (2 pi f)^2 (~0.11 m at 1.5 Hz) at every corner,
// so the body sits level.
float staticCompression(const CarSettings& s) {
    const float w = 2.0f * std::numbers::pi_v<float> * s.springHz;
    return kG / (w * w);
}

btTransform poseTransform(const CarSettings& s, const GroundPose& pose) {
    // Roll + = left side lower is a negative rotation about the car's forward (+Z) axis.
    const btQuaternion yaw(btVector3(0, 1, 0), pose.yawRad);
    const btQuaternion roll(btVector3(0, 0, 1), -pose.rollRad);
    const btQuaternion q = yaw * roll;
    const btVector3 up = btMatrix3x3(q).getColumn(1);
    return btTransform(q, toBt(pose.position) + up * s.cogHeightM);
}

}  // namespace

struct Car::Bullet {
    btBoxShape box;
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<GroundRaycaster> raycaster;
    btRaycastVehicle::btVehicleTuning tuning;
    std::unique_ptr<btRaycastVehicle> vehicle;

    explicit Bullet(const CarSettings& s)
        : box(btVector3(s.bodyWidthM / 2, s.cogHeightM - s.bodyGroundClearanceM, s.bodyLengthM / 2)) {}
};

Car::Car(btDiscreteDynamicsWorld& world, const CarSettings& s, const GroundPose& pose)
    : s_(s), world_(world), bt_(std::make_unique<Bullet>(s)), powertrain_(s) {
    // Body frame: origin at the centre of mass, +X left, +Y up, +Z forward (CarState.h). The collision
    // box is the lower body (sills to waistline), centred on the centre of mass so that Bullet needs no
    // compound shape; the greenhouse above it never touches a 1 m barrier upright.
    btVector3 inertia(0, 0, 0);
    bt_->box.calculateLocalInertia(s.massKg, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(s.massKg, nullptr, &bt_->box, inertia);
    info.m_startWorldTransform = poseTransform(s, pose);
    info.m_friction = 0.4f;     // body against barrier: painted steel on steel, sliding
    info.m_restitution = 0.1f;
    bt_->body = std::make_unique<btRigidBody>(info);
    bt_->body->setActivationState(DISABLE_DEACTIVATION);  // a parked car must still respond to input
    world.addRigidBody(bt_->body.get(), btBroadphaseProxy::DefaultFilter, kGroundGroup | kBarrierGroup);

    bt_->raycaster = std::make_unique<GroundRaycaster>(world);
    bt_->vehicle = std::make_unique<btRaycastVehicle>(bt_->tuning, bt_->body.get(), bt_->raycaster.get());
    bt_->vehicle->setCoordinateSystem(0, 1, 2);  // Bullet's "right" index = our X; up Y; forward Z
    world.addAction(bt_->vehicle.get());

    // Axle positions from the weight split: the centre of mass lies (1 - front share) of the wheelbase
    // behind the front axle.
    const float a = s.wheelbaseM * (1.0f - s.frontWeightFraction);
    const float b = s.wheelbaseM * s.frontWeightFraction;
    const float staticLen = s.suspensionRestM - staticCompression(s);
    const float hardPointY = (s.wheelRadiusM - s.cogHeightM) + staticLen;
    const btVector3 down(0, -1, 0);
    const btVector3 axle(-1, 0, 0);  // Bullet's wheel forward is up x axle = +Z with this axle
    const float w = 2.0f * std::numbers::pi_v<float> * s.springHz;
    for (int i = 0; i < 4; ++i) {
        const bool front = i < 2;
        const float x = (i % 2 == 0 ? 1.0f : -1.0f) * s.trackWidthM / 2;  // even index = left (+X)
        const float z = front ? a : -b;
        btWheelInfo& wi = bt_->vehicle->addWheel(btVector3(x, hardPointY, z), down, axle, s.suspensionRestM,
                                                 s.wheelRadiusM, bt_->tuning, front);
        // Bullet multiplies stiffness and damping by the chassis mass, so they are given per kg of car.
        const float cornerMass = s.massKg * (front ? s.frontWeightFraction : 1.0f - s.frontWeightFraction) / 2;
        const float k = w * w * cornerMass;                // N/m
        const float cCrit = 2.0f * std::sqrt(k * cornerMass);  // N s/m
        wi.m_suspensionStiffness = k / s.massKg;
        wi.m_wheelsDampingCompression = s.damperRatioCompression * cCrit / s.massKg;
        wi.m_wheelsDampingRelaxation = s.damperRatioRebound * cCrit / s.massKg;
        wi.m_maxSuspensionTravelCm = s.suspensionTravelM * 100.0f;
        wi.m_maxSuspensionForce = s.maxSuspensionForceN;
        wi.m_rollInfluence = s.rollInfluence;
        wi.m_frictionSlip = 1.0f;
    }
    place(pose);
}

Car::~Car() {
    world_.removeAction(bt_->vehicle.get());
    world_.removeRigidBody(bt_->body.get());
}

const btRigidBody* Car::body() const { return bt_->body.get(); }

void Car::setGroundCandidates(std::span<const btCollisionObject* const> objects) {
    bt_->raycaster->candidates.assign(objects.begin(), objects.end());
}

void Car::place(const GroundPose& pose) {
    btRigidBody& body = *bt_->body;
    const btTransform t = poseTransform(s_, pose);
    body.setWorldTransform(t);
    body.setInterpolationWorldTransform(t);
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setAngularVelocity(btVector3(0, 0, 0));
    body.setInterpolationLinearVelocity(btVector3(0, 0, 0));
    body.setInterpolationAngularVelocity(btVector3(0, 0, 0));
    body.clearForces();
    btRaycastVehicle& v = *bt_->vehicle;
    const float staticLen = s_.suspensionRestM - staticCompression(s_);
    for (int i = 0; i < v.getNumWheels(); ++i) {
        btWheelInfo& wi = v.getWheelInfo(i);
        // btWheelInfo leaves the ray-cast results and the spring force uninitialised until the first
        // Bullet step; every field read before then is set here, or fresh worlds would not be identical.
        btWheelInfo::RaycastInfo& ri = wi.m_raycastInfo;
        ri.m_suspensionLength = staticLen;
        ri.m_groundObject = nullptr;
        ri.m_isInContact = false;
        ri.m_contactNormalWS = btVector3(0, 1, 0);
        ri.m_contactPointWS = btVector3(0, 0, 0);
        ri.m_hardPointWS = btVector3(0, 0, 0);
        ri.m_wheelDirectionWS = btVector3(0, -1, 0);
        ri.m_wheelAxleWS = btVector3(-1, 0, 0);
        const float share = i < 2 ? s_.frontWeightFraction : 1.0f - s_.frontWeightFraction;
        wi.m_wheelsSuspensionForce = s_.massKg * kG * share / 2;  // the static load it is spawned with
        wi.m_clippedInvContactDotSuspension = 1;
        wi.m_skidInfo = 1;
        wi.m_suspensionRelativeVelocity = 0;
        wi.m_rotation = 0;
        wi.m_deltaRotation = 0;
        wi.m_engineForce = 0;
        wi.m_brake = 0;
        wi.m_steering = 0;
        v.updateWheelTransform(i, false);
    }
    powertrain_.reset();
    pedals_.reset();
    lastDrive_ = {};
    lastPedals_ = {};
    steerInput_ = 0.0f;
}

void Car::prepareStep(const Controls& c, const std::array<Surface, 4>& surfaces, float dtS) {
    btRigidBody& body = *bt_->body;
    btRaycastVehicle& v = *bt_->vehicle;
    const btVector3 fwd = body.getWorldTransform().getBasis().getColumn(2);
    const btVector3 vel = body.getLinearVelocity();
    const float speed = fwd.dot(vel);

    lastPedals_ = pedals_.update(c, speed, dtS);

    // Steering: a rack cannot move instantly; limit the rate, then split the angle with Ackermann
    // geometry so both front wheels turn about one point on the rear axle line. The lock is the
    // equivalent single-track ("bicycle") angle d: the rear axle centre turns on radius R = L / tan d,
    // the inner wheel gets atan(L / (R - t/2)), the outer one atan(L / (R + t/2)).
    const float maxStep = s_.steerRatePerS * dtS;
    steerInput_ += std::clamp(c.steer - steerInput_, -maxStep, maxStep);
    const float tanD = std::tan(std::abs(steerInput_) * s_.steerLockRad);
    const float halfT = s_.trackWidthM / 2;
    const float inner = std::atan(s_.wheelbaseM * tanD / (s_.wheelbaseM - halfT * tanD));
    const float outer = std::atan(s_.wheelbaseM * tanD / (s_.wheelbaseM + halfT * tanD));
    // Bullet's steering angle is + towards +X = left; the input is + = right.
    const float sign = steerInput_ > 0 ? -1.0f : 1.0f;
    const bool rightTurn = steerInput_ > 0;
    v.setSteeringValue(sign * (rightTurn ? outer : inner), 0);
    v.setSteeringValue(sign * (rightTurn ? inner : outer), 1);

    lastDrive_ = powertrain_.update(lastPedals_.throttle, lastPedals_.reverse, speed, dtS);

    const float brakeTotal = lastPedals_.brake * s_.maxBrakeForceN;
    const float motionSign = speed > 0.05f ? 1.0f : (speed < -0.05f ? -1.0f : 0.0f);
    for (int i = 0; i < 4; ++i) {
        btWheelInfo& wi = v.getWheelInfo(i);
        const bool front = i < 2;
        const SurfaceProperties surf = surfaceProperties(surfaces[static_cast<std::size_t>(i)]);
        wi.m_frictionSlip = surf.friction;
        // Normal load from the spring of the last step; 0 in the air.
        const float load = wi.m_raycastInfo.m_groundObject != nullptr ? std::min(wi.m_wheelsSuspensionForce, s_.maxSuspensionForceN) : 0.0f;
        const float grip = s_.absSlipMargin * surf.friction * load;
        const float rolling = surf.rollingResistance * load;
        const float share = front ? s_.brakeFrontFraction / 2 : (1.0f - s_.brakeFrontFraction) / 2;
        // ABS: the disc brakes could lock the wheels (maxBrakeForceN > mu m g); the ABS keeps each tyre
        // just below its grip limit instead.
        const float brake = std::min(brakeTotal * share, grip);
        float drive = 0.0f;
        if (front && brakeTotal <= 0.0f) {
            // Traction control: the same limit on the driven wheels.
            // The rigid body only knows the car's translational mass, so the force that also has to spin
            // up the rotating parts is scaled by m / (m + m_rot); braking ignores this (a few per cent).
            const float inertiaScale = s_.massKg / (s_.massKg + lastDrive_.rotatingMassKg);
            drive = std::clamp(lastDrive_.driveForceN * inertiaScale / 2, -grip, grip);
            if (drive != 0.0f) drive -= motionSign * rolling;
        }
        // Bullet uses the engine force when it is non-zero, otherwise a brake impulse cap (N s per step)
        // that drives the contact's rolling speed towards zero: brakes plus rolling resistance, which
        // also holds a parked car in place instead of letting it creep.
        wi.m_engineForce = drive;
        wi.m_brake = drive != 0.0f ? 0.0f : (brake + rolling) * dtS;
    }

    // Aerodynamic drag, F = 1/2 rho Cd A |v| v, at the centre of mass (no lift or pitch moment modelled).
    const float k = 0.5f * s_.airDensity * s_.dragCoefficient * s_.frontalAreaM2;
    body.applyCentralForce(-k * vel.length() * vel);
}

std::array<glm::vec3, 4> Car::contactPoints() const {
    std::array<glm::vec3, 4> out{};
    const btRaycastVehicle& v = *bt_->vehicle;
    for (int i = 0; i < 4; ++i) {
        const btWheelInfo& wi = v.getWheelInfo(i);
        out[static_cast<std::size_t>(i)] = wi.m_raycastInfo.m_groundObject != nullptr ? toGlm(wi.m_raycastInfo.m_contactPointWS)
                                                                            : toGlm(wi.m_raycastInfo.m_hardPointWS);
    }
    return out;
}

CarState Car::readState(std::uint64_t tick, double timeS) const {
    CarState st;
    const btRigidBody& body = *bt_->body;
    const btTransform& t = body.getWorldTransform();
    st.tick = tick;
    st.timeS = timeS;
    st.position = toGlm(t.getOrigin());
    st.orientation = toGlm(t.getRotation());
    st.velocity = toGlm(body.getLinearVelocity());
    const btVector3 fwd = t.getBasis().getColumn(2);
    st.yawRad = std::atan2(fwd.x(), fwd.z());
    st.speedMps = fwd.dot(body.getLinearVelocity());
    st.steerInput = steerInput_;
    st.throttle = lastPedals_.throttle;
    st.brake = lastPedals_.brake;
    st.gear = lastDrive_.gear;
    st.engineRpm = lastDrive_.engineRpm;
    // updateWheelTransform only refreshes Bullet's cached wheel transforms (it is also the first thing the
    // next step does), so reading state stays logically const.
    btRaycastVehicle& v = *bt_->vehicle;
    st.steerRad = 0.5f * (v.getSteeringValue(0) + v.getSteeringValue(1));
    for (int i = 0; i < 4; ++i) {
        // updateWheelTransform clears m_isInContact (Bullet recomputes it in the next ray cast), so contact
        // is judged by m_groundObject, which only the ray cast sets.
        v.updateWheelTransform(i, false);
        const btWheelInfo& wi = v.getWheelInfo(i);
        WheelState& w = st.wheels[static_cast<std::size_t>(i)];
        const btTransform& wt = wi.m_worldTransform;
        w.position = toGlm(wt.getOrigin());
        // Bullet's wheel basis columns are (axle = car right, forward, up); ours are (left, up, forward).
        const btMatrix3x3& m = wt.getBasis();
        const btMatrix3x3 ours(-m[0][0], m[0][2], m[0][1],
                               -m[1][0], m[1][2], m[1][1],
                               -m[2][0], m[2][2], m[2][1]);
        btQuaternion q;
        ours.getRotation(q);
        w.orientation = toGlm(q);
        w.steerRad = wi.m_steering;
        w.spinRad = wi.m_rotation;
        w.suspensionM = wi.m_raycastInfo.m_suspensionLength;
        w.onGround = wi.m_raycastInfo.m_groundObject != nullptr;
    }
    return st;
}

}  // namespace hd
