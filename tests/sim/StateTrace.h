#pragma once
// StateTrace: one line of text per tick holding every field of the simulation's observable state at full
// precision (floats as C99 hexfloats, "%a", which print every bit), for the determinism tests: two
// traces are byte-identical exactly when the states were bit-identical, -0 vs +0 and NaN payloads
// included, which `==` on floats does not see.
//
// The structured bindings below name every member of CarState and WheelState: a field added to either
// struct makes them fail to compile until it is added here too, so no field escapes the trace.

#include <cstdio>
#include <string>

#include "sim/Simulation.h"

namespace hd::test {

namespace trace {

inline void put(std::string& out, double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a ", v);
    out += buf;
}
inline void put(std::string& out, float v) { put(out, static_cast<double>(v)); }
inline void put(std::string& out, long long v) { out += std::to_string(v) + ' '; }
inline void put(std::string& out, const glm::vec3& v) {
    for (int i = 0; i < 3; ++i) put(out, v[i]);
}
inline void put(std::string& out, const glm::quat& q) {
    for (int i = 0; i < 4; ++i) put(out, q[i]);
}

}  // namespace trace

/// Every CarState field, full precision, space-separated, no newline.
inline std::string carTrace(const CarState& s) {
    using trace::put;
    std::string out;
    out.reserve(1024);
    const auto& [tick, timeS, position, orientation, velocity, yawRad, speedMps, steerRad, steerInput, throttle, brake, gear,
                 engineRpm, wheels] = s;
    put(out, static_cast<long long>(tick));
    put(out, timeS);
    put(out, position);
    put(out, orientation);
    put(out, velocity);
    for (float v : {yawRad, speedMps, steerRad, steerInput, throttle, brake}) put(out, v);
    put(out, static_cast<long long>(gear));
    put(out, engineRpm);
    for (const WheelState& w : wheels) {
        const auto& [wPosition, wOrientation, wSteerRad, wSpinRad, wSuspensionM, wOnGround] = w;
        put(out, wPosition);
        put(out, wOrientation);
        for (float v : {wSteerRad, wSpinRad, wSuspensionM}) put(out, v);
        put(out, static_cast<long long>(wOnGround));
    }
    return out;
}

/// One tick of a drive: the car, the controls the tick applied (serialize() round-trips them exactly), where the car is on the track and the
/// lap timer, full precision, one line with its newline.
inline std::string tickTrace(const Simulation& sim) {
    using trace::put;
    std::string out = carTrace(sim.car());
    out += "| " + serialize(sim.appliedControls()) + " | ";
    const TrackStatus& st = sim.trackStatus();
    put(out, st.projection.s);
    put(out, st.projection.lateral);
    put(out, static_cast<long long>(st.projection.index));
    for (Surface w : st.wheelSurface) put(out, static_cast<long long>(w));
    put(out, static_cast<long long>(st.onTrack));
    put(out, static_cast<long long>(st.touchingBarrier));
    put(out, static_cast<long long>(sim.laps().lap()));
    for (double lap : sim.laps().lapTimes()) put(out, lap);
    out += '\n';
    return out;
}

}  // namespace hd::test
