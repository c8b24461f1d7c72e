#include "sim/Simulation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <glm/geometric.hpp>

#include "sim/Car.h"

namespace hd {

namespace {

btVector3 toBt(const glm::vec3& v) { return {v.x, v.y, v.z}; }

constexpr int kBarrierTag = 0xba77;  // btCollisionObject user index of barrier chunks
constexpr float kLostBelowY = -30.0f; // m; the track surface never goes below ~-5 m (banking is limited to 20 deg)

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
    std::vector<std::unique_ptr<StaticMesh>> ground;    // track surface, in chunks along the lap
    std::vector<std::unique_ptr<StaticMesh>> barriers;  // walls, same chunks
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
        for (auto& m : ground) world.removeRigidBody(m->body.get());
        for (auto& m : barriers) world.removeRigidBody(m->body.get());
    }

    void buildWorld() {
        world.setGravity(btVector3(0, -9.81f, 0));
        // Bullet recomputes every object's bounding box each step by default; the track never moves.
        world.setForceUpdateAllAabbs(false);
        if (!track) {
            planeShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0.0f);
            btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, planeShape.get());
            info.m_friction = 0.4f;
            plane = std::make_unique<btRigidBody>(info);
            world.addRigidBody(plane.get(), Car::kGroundGroup, btBroadphaseProxy::DefaultFilter);
        }
        if (track) buildTrackMeshes();
    }

    // The ground is one strip per sample interval across the whole cross-section (asphalt, kerbs, grass,
    // and an apron past the barriers so the walls stand on something); the barriers are vertical walls at
    // +-barrierOffset. Both come from Track::surfacePoint, the same function the renderer's mesh uses.
    // They are cut into chunks of kChunk samples so the broadphase pairs the car only with the few
    // chunks around it (one mesh for the whole lap overlaps the car everywhere and costs a BVH query
    // per tick).
    static constexpr std::size_t kChunk = 48;  // samples per ground/barrier piece

    void buildTrackMeshes() {
        const auto& smp = track->samples();
        const std::size_t n = smp.size();
        const double apron = 3.0;
        const double hw = track->definition().halfWidth;
        const double kerb = track->definition().kerbWidth;
        const double bo = smp.front().barrierOffset;
        const std::vector<double> cross{-(bo + apron), -bo, -(hw + kerb), -hw, 0.0, hw, hw + kerb, bo, bo + apron};
        const int m = static_cast<int>(cross.size());
        const float h = static_cast<float>(track->definition().barrierHeight);
        for (std::size_t first = 0; first < n; first += kChunk) {
            const std::size_t last = std::min(first + kChunk, n);  // strips first..last-1, last wraps to 0
            auto g = std::make_unique<StaticMesh>();
            auto b = std::make_unique<StaticMesh>();
            for (std::size_t i = first; i <= last; ++i) {
                const double s = smp[i % n].s;
                for (double lat : cross) g->vertices.push_back(toBt(track->surfacePoint(s, lat)));
                for (double lat : {-bo, bo}) {
                    const btVector3 base = toBt(track->surfacePoint(s, lat));
                    b->vertices.push_back(base - btVector3(0, 0.2f, 0));
                    b->vertices.push_back(base + btVector3(0, h, 0));
                }
            }
            for (int i = 0; i < static_cast<int>(last - first); ++i) {
                for (int k = 0; k + 1 < m; ++k) g->quad(i * m + k, i * m + k + 1, (i + 1) * m + k + 1, (i + 1) * m + k);
                b->quad(i * 4 + 0, (i + 1) * 4 + 0, (i + 1) * 4 + 1, i * 4 + 1);  // right wall
                b->quad(i * 4 + 2, (i + 1) * 4 + 2, (i + 1) * 4 + 3, i * 4 + 3);  // left wall
            }
            g->finish();
            b->finish();
            b->body->setUserIndex(kBarrierTag);
            world.addRigidBody(g->body.get(), Car::kGroundGroup, btBroadphaseProxy::DefaultFilter);
            world.addRigidBody(b->body.get(), Car::kBarrierGroup, btBroadphaseProxy::DefaultFilter);
            ground.push_back(std::move(g));
            barriers.push_back(std::move(b));
        }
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
        // Wheels are within ~2.5 m of the centre of mass, so their place on the track follows from the
        // car's projection and the local frame there; in the tightest bend (radius ~14 m) this is off by
        // at most ~0.1 m laterally, well inside a 1 m kerb, and saves four nearest-point searches a tick.
        const TrackSample here = track->sampleAt(status.projection.s);
        const auto contacts = car->contactPoints();
        bool anyPaved = false;
        for (std::size_t i = 0; i < 4; ++i) {
            const glm::vec3 d = contacts[i] - state.position;
            const double s = status.projection.s + static_cast<double>(glm::dot(d, here.tangent));
            const float lateral = status.projection.lateral + glm::dot(d, here.left);
            status.wheelSurface[i] = track->surfaceAt(s, lateral);
            anyPaved = anyPaved || status.wheelSurface[i] != Surface::Grass;
        }
        status.onTrack = anyPaved;
        status.touchingBarrier = false;
        const int manifolds = dispatcher.getNumManifolds();
        for (int i = 0; i < manifolds; ++i) {
            const btPersistentManifold* mf = dispatcher.getManifoldByIndexInternal(i);
            const bool involves = (mf->getBody0() == car->body() && mf->getBody1()->getUserIndex() == kBarrierTag) ||
                                  (mf->getBody1() == car->body() && mf->getBody0()->getUserIndex() == kBarrierTag);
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
    if (m.track) {
        // The wheels are within a few metres of the centre of mass; the piece under it and its two
        // neighbours always contain every wheel's contact point.
        const std::size_t pieces = m.ground.size();
        const std::size_t k = m.status.projection.index / Impl::kChunk;
        const btCollisionObject* near[3] = {m.ground[(k + pieces - 1) % pieces]->body.get(), m.ground[k % pieces]->body.get(),
                                            m.ground[(k + 1) % pieces]->body.get()};
        m.car->setGroundCandidates(std::span(near, pieces >= 3 ? 3 : pieces));
    }
    m.car->prepareStep(m.applied, m.status.wheelSurface, dt);
    // maxSubSteps = 0: exactly one internal step of dt, no accumulator or interpolation inside Bullet;
    // the fixed timestep is ours (FixedTimestep.h).
    m.world.stepSimulation(dt, 0, dt);
    ++m.tick;
    m.previous = m.state;
    m.state = m.car->readState(m.tick, static_cast<double>(m.tick) * m.dt);
    m.refreshStatus(false);
    // Thrown over a barrier (only possible after a violent crash): there is no ground out there, so the
    // car is put back on the track rather than falling for ever.
    if (m.track && m.state.position.y < kLostBelowY) resetToTrack();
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

void Simulation::drawDebug(DebugDraw& draw) const {
    const Impl& m = *impl_;
    const auto contacts = m.car->contactPoints();
    for (std::size_t i = 0; i < 4; ++i) {
        const WheelState& w = m.state.wheels[i];
        glm::vec3 rgb(0.7f);
        if (w.onGround) {
            switch (m.status.wheelSurface[i]) {
                case Surface::Asphalt: rgb = glm::vec3(0.3f); break;
                case Surface::Kerb: rgb = glm::vec3(0.9f, 0.1f, 0.1f); break;
                case Surface::Grass: rgb = glm::vec3(0.1f, 0.8f, 0.1f); break;
            }
        }
        draw.line(w.position, contacts[i], rgb);
    }
    draw.line(m.state.position, m.state.position + m.state.velocity * 0.5f, glm::vec3(0.2f, 0.4f, 1.0f));
    if (m.track) {
        const glm::vec3 centre = m.track->surfacePoint(m.status.projection.s, 0.0);
        draw.line(m.state.position, centre, glm::vec3(1.0f));
    }
}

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
