#pragma once
// Shared helpers for the simulation tests: a flat-ground simulation and `simulate(seconds, controls)`.

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "sim/Simulation.h"

namespace hd::test {

inline float speedKmh(const Simulation& sim) { return sim.car().speedMps * 3.6f; }

/// Runs `seconds` of simulated time with constant controls; calls onTick after every tick if given.
inline void simulate(Simulation& sim, double seconds, const Controls& controls,
                     const std::function<void(const Simulation&)>& onTick = {}) {
    const auto ticks = static_cast<long>(std::llround(seconds / sim.dt()));
    for (long i = 0; i < ticks; ++i) {
        sim.step(controls);
        if (onTick) onTick(sim);
    }
}

/// Steps with `controls` until `done` holds or `maxSeconds` pass; returns true if `done` held.
inline bool simulateUntil(Simulation& sim, double maxSeconds, const Controls& controls,
                          const std::function<bool(const Simulation&)>& done) {
    const auto ticks = static_cast<long>(std::llround(maxSeconds / sim.dt()));
    for (long i = 0; i < ticks; ++i) {
        sim.step(controls);
        if (done(sim)) return true;
    }
    return false;
}

inline Controls throttle(float t) {
    Controls c;
    c.throttle = t;
    return c;
}
inline Controls zone(PedalZone z, float steer = 0.0f) {
    Controls c;
    c.zone = z;
    c.steer = steer;
    return c;
}

inline std::filesystem::path dataDir() { return HANDDRIVE_DATA_DIR; }

inline std::shared_ptr<const Track> defaultTrack() {
    static std::shared_ptr<const Track> track = [] {
        auto t = Track::load(trackPath(dataDir(), "default"));
        return t ? std::make_shared<const Track>(std::move(*t)) : nullptr;
    }();
    return track;
}

}  // namespace hd::test
