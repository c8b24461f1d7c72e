#pragma once
// Simulation: one car on one track (or on endless flat ground), advanced in fixed ticks.
//
// Time and input are pushed in: `step(controls)` advances exactly one tick of `dt()` seconds and never
// reads a clock. Each Simulation builds its own Bullet world from scratch, so two instances fed the
// same Controls produce identical CarStates tick for tick (tests/sim/DeterminismTest.cpp).

#include <array>
#include <cstdint>
#include <memory>

#include "sim/CarSettings.h"
#include "sim/CarState.h"
#include "sim/Controls.h"
#include "sim/DebugDraw.h"
#include "sim/LapTimer.h"
#include "sim/Surface.h"
#include "sim/Track.h"

namespace hd {

struct SimulationSettings {
    double tickRateHz = 240.0;  ///< physics ticks per simulated second (one Bullet step each); 60..1000
    CarSettings car;            ///< the car
    /// Flat-ground mode only (no track): start position (m) and heading (radians, see CarState.h).
    glm::vec3 flatStartPosition{0.0f};
    float flatStartYawRad = 0.0f;
    /// Track mode: the car starts this far behind the start/finish line, m, on the centre line.
    double gridOffsetM = 8.0;
};

/// Where the car is on the circuit, refreshed every tick.
struct TrackStatus {
    TrackProjection projection;          ///< of the chassis centre
    std::array<Surface, 4> wheelSurface{};///< under each wheel (FL, FR, RL, RR), Asphalt on flat ground
    bool onTrack = true;                 ///< at least one wheel on asphalt or kerb (the motorsport track-limits rule)
    bool touchingBarrier = false;        ///< the body touches a barrier this tick
};

class Simulation {
public:
    /// track == nullptr: flat-ground mode, an endless asphalt plane at y = 0 (physics tests).
    explicit Simulation(std::shared_ptr<const Track> track, SimulationSettings settings = {});
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Advances exactly one tick with these controls. They are sanitized first (NaN/inf -> 0, ranges
    /// clamped), so nothing invalid reaches Bullet; controls.tick is ignored.
    void step(const Controls& controls);

    /// State after the latest tick, and the one before it (for render interpolation). CarState::velocity is
    /// Bullet's body velocity, read after the vehicle's suspension impulse of the tick: a car at rest
    /// reads +g*dt (~4 cm/s at 240 Hz) vertically although it does not move; speedMps is unaffected.
    const CarState& car() const;
    const CarState& previousCar() const;
    /// The sanitized controls the latest tick applied (default Controls before the first tick).
    const Controls& appliedControls() const;

    /// Track, or nullptr in flat-ground mode.
    const Track* track() const;
    const TrackStatus& trackStatus() const;
    /// Lap timing (inactive in flat-ground mode: lap() stays 0).
    const LapTimer& laps() const;

    /// Puts the car back on the nearest centre-line point, facing the direction of travel, at rest,
    /// wheels on the ground. In flat-ground mode: back to the start pose. Lap timing continues.
    void resetToTrack();

    /// Describes the latest tick as lines: each wheel's suspension ray from hub to contact (grey in the
    /// air, dark grey on asphalt, red on a kerb, green on grass), the velocity over the next 0.5 s (blue),
    /// and the chassis to its nearest centre-line point (white).
    void drawDebug(DebugDraw& draw) const;

    std::uint64_t tick() const;
    /// Simulated time, s (tick * dt).
    double time() const;
    /// Tick length, s.
    double dt() const;
    const SimulationSettings& settings() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hd
