#include "sim/Simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "sim/Car.h"

namespace hd {

namespace {

btVector3 toBt(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// Triangle soup kept alive next to the Bullet shape that indexes into it.
struct StaticMesh {
    std::vector<btVector3> vertices;
    std::vector<int> indices;
    std::unique_ptr<btTriangleIndexVertexArray> array;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
    std::unique_ptr<btRigidBody> body;

    void quad(int a, int b, int c, int d) {  // a-b-c-d counter-clockwise seen from the front
        indices.insert(indices.end(), {a, b, c, a, c, d});
    }
    void finish() {
        array = std::make_unique<btTriangleIndexVertexArray>(
            static_cast<int>(indices.size() / 3), indices.data(), static_cast<int>(3 * sizeof(int)),
            static_cast<int>(vertices.size()), &vertices[0][0], static_cast<int>(sizeof(btVector3)));
        shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), true);
        btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, shape.get());
        info.m_friction = 0.4f;
        info.m_restitution = 0.1f;
        body = std::make_unique<btRigidBody>(info);
    }
};

}  // namespace

struct Simulation::Impl {
    SimulationSettings settings;
    std::shared_ptr<const Track> track;
    double dt = 1.0 / 240.0;
    std::uint64_t tick = 0;

    // Bullet world, in construction order (destroyed in reverse).
    btDefaultCollisionConfiguration collisionConfig;
    btCollisionDispatcher dispatcher{&collisionConfig};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collisionConfig};

    std::unique_ptr<btStaticPlaneShape> planeShape;
    std::unique_ptr<btRigidBody> plane;
    StaticMesh ground;
    StaticMesh barriers;
    std::unique_ptr<Car> car;

    CarState state;
    CarState previous;
    Controls applied;
    TrackStatus status;
    LapTimer laps{1.0, {}};

    Impl(std::shared_ptr<const Track> t, SimulationSettings s)
        : settings(std::move(s)), track(std::move(t)) {}

    ~Impl() {
        car.reset();
        if (plane) world.removeRigidBody(plane.get());
        if (ground.body) world.removeRigidBody(ground.body.get());
        if (barriers.body) world.removeRigidBody(barriers.body.get());
    }

    void buildWorld() {
        world.setGravity(btVector3(0, -9.81f, 0));
        // Flat ground, or in track mode a catch floor well below the circuit for a car thrown over a
        // barrier (it cannot be reached while driving).
        const float planeY = track ? -10.0f : 0.0f;
        planeShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), planeY);
        btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, planeShape.get());
        info.m_friction = 0.4f;
        plane = std::make_unique<btRigidBody>(info);
        world.addRigidBody(plane.get(), Car::kGroundGroup, btBroadphaseProxy::DefaultFilter);
        if (track) buildTrackMeshes();
    }

    // The ground is one strip per sample interval across the whole cross-section (asphalt, kerbs, grass,
    // and an apron past the barriers so the walls stand on something); the barriers are vertical walls at
    // +-barrierOffset. Both come from Track::surfacePoint, the same function the renderer's mesh uses.
    void buildTrackMeshes() {
        const auto& smp = track->samples();
        const int n = static_cast<int>(smp.size());
        const double apron = 3.0;
        const double hw = track->definition().halfWidth;
        const double kerb = track->definition().kerbWidth;
        const double bo = smp.front().barrierOffset;
        const std::vector<double> cross{-(bo + apron), -bo, -(hw + kerb), -hw, 0.0, hw, hw + kerb, bo, bo + apron};
        const int m = static_cast<int>(cross.size());
        for (int i = 0; i < n; ++i)
            for (double lat : cross) ground.vertices.push_back(toBt(track->surfacePoint(smp[static_cast<std::size_t>(i)].s, lat)));
        for (int i = 0; i < n; ++i) {
            const int a = i * m;
            const int b = ((i + 1) % n) * m;
            for (int k = 0; k + 1 < m; ++k) ground.quad(a + k, a + k + 1, b + k + 1, b + k);
        }
        ground.finish();
        world.addRigidBody(ground.body.get(), Car::kGroundGroup, btBroadphaseProxy::DefaultFilter);

        const float h = static_cast<float>(track->definition().barrierHeight);
        for (int i = 0; i < n; ++i) {
            for (double lat : {-bo, bo}) {
                const btVector3 base = toBt(track->surfacePoint(smp[static_cast<std::size_t>(i)].s, lat));
                barriers.vertices.push_back(base - btVector3(0, 0.2f, 0));
                barriers.vertices.push_back(base + btVector3(0, h, 0));
            }
        }
        for (int i = 0; i < n; ++i) {
            const int a = i * 4;
            const int b = ((i + 1) % n) * 4;
            barriers.quad(a + 0, b + 0, b + 1, a + 1);  // right wall
            barriers.quad(a + 2, b + 2, b + 3, a + 3);  // left wall
        }
        barriers.finish();
        world.addRigidBody(barriers.body.get(), Car::kBarrierGroup, btBroadphaseProxy::DefaultFilter);
    }

    GroundPose startPose() const {
        if (!track) return {settings.flatStartPosition, settings.flatStartYawRad, 0.0f};
        return poseAt(track->length() - settings.gridOffsetM);
    }

    GroundPose poseAt(double s) const {
        const TrackSample smp = track->sampleAt(s);
        return {smp.position, std::atan2(smp.tangent.x, smp.tangent.z), smp.bankingRad};
    }

    void refreshStatus(bool initial) {
        if (!track) {
            status.onTrack = true;
            status.wheelSurface.fill(Surface::Asphalt);
            return;
        }
        const TrackProjection* hint = initial ? nullptr : &status.projection;
        status.projection = track->project(state.position, hint);
        const auto contacts = car->contactPoints();
        bool anyPaved = false;
        for (std::size_t i = 0; i < 4; ++i) {
            const TrackProjection p = track->project(contacts[i], &status.projection);
            status.wheelSurface[i] = track->surfaceAt(p.s, p.lateral);
            anyPaved = anyPaved || status.wheelSurface[i] != Surface::Grass;
        }
        status.onTrack = anyPaved;
        status.touchingBarrier = false;
        const int manifolds = dispatcher.getNumManifolds();
        for (int i = 0; i < manifolds; ++i) {
            const btPersistentManifold* mf = dispatcher.getManifoldByIndexInternal(i);
            const bool involves = (mf->getBody0() == car->body() && mf->getBody1() == barriers.body.get()) ||
                                  (mf->getBody1() == car->body() && mf->getBody0() == barriers.body.get());
            if (!involves) continue;
            for (int c = 0; c < mf->getNumContacts(); ++c)
                if (mf->getContactPoint(c).getDistance() < 0.01f) status.touchingBarrier = true;
        }
        laps.update(static_cast<double>(tick) * dt, status.projection.s);
    }
};

Simulation::Simulation(std::shared_ptr<const Track> track, SimulationSettings settings)
    : impl_(std::make_unique<Impl>(std::move(track), std::move(settings))) {
    Impl& m = *impl_;
    assert(m.settings.tickRateHz >= 60.0 && m.settings.tickRateHz <= 1000.0 &&
           "SimulationSettings::tickRateHz must be within 60..1000 Hz");
    m.dt = 1.0 / std::clamp(m.settings.tickRateHz, 60.0, 1000.0);
    m.buildWorld();
    if (m.track) m.laps = LapTimer(m.track->length(), m.track->checkpoints());
    m.car = std::make_unique<Car>(m.world, m.settings.car, m.startPose());
    m.state = m.car->readState(0, 0.0);
    m.previous = m.state;
    m.refreshStatus(true);
}

Simulation::~Simulation() = default;

void Simulation::step(const Controls& controls) {
    Impl& m = *impl_;
    m.applied = sanitized(controls);
    m.applied.tick = static_cast<std::uint32_t>(m.tick);
    const auto dt = static_cast<float>(m.dt);
    m.car->prepareStep(m.applied, m.status.wheelSurface, dt);
    // maxSubSteps = 0: exactly one internal step of dt, no accumulator or interpolation inside Bullet;
    // the fixed timestep is ours (FixedTimestep.h).
    m.world.stepSimulation(dt, 0, dt);
    ++m.tick;
    m.previous = m.state;
    m.state = m.car->readState(m.tick, static_cast<double>(m.tick) * m.dt);
    m.refreshStatus(false);
}

const CarState& Simulation::car() const { return impl_->state; }
const CarState& Simulation::previousCar() const { return impl_->previous; }
const Controls& Simulation::appliedControls() const { return impl_->applied; }
const Track* Simulation::track() const { return impl_->track.get(); }
const TrackStatus& Simulation::trackStatus() const { return impl_->status; }
const LapTimer& Simulation::laps() const { return impl_->laps; }
std::uint64_t Simulation::tick() const { return impl_->tick; }
double Simulation::time() const { return static_cast<double>(impl_->tick) * impl_->dt; }
double Simulation::dt() const { return impl_->dt; }
const SimulationSettings& Simulation::settings() const { return impl_->settings; }

void Simulation::resetToTrack() {
    Impl& m = *impl_;
    const GroundPose pose = m.track ? m.poseAt(m.status.projection.s) : m.startPose();
    m.car->place(pose);
    // Contacts cached against the old pose would push the car for one step.
    m.world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
        const_cast<btRigidBody*>(m.car->body())->getBroadphaseHandle(), &m.dispatcher);
    m.state = m.car->readState(m.tick, time());
    m.previous = m.state;
    // The lap timer sees the jump and ignores it if it is large (LapTimer::update).
    m.refreshStatus(false);
}

}  // namespace hd
