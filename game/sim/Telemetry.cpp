#include "sim/Telemetry.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace hd {

std::string telemetryRow(const Simulation& sim) {
    const CarState& c = sim.car();
    const double t = sim.time();
    const double yawDeg = static_cast<double>(c.yawRad) * 180.0 / std::numbers::pi;
    const std::string_view zone = toString(sim.appliedControls().zone);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.4f,%.4f,%.4f,%.*s,%d,%d,%.4f,%d", t,
                  static_cast<double>(c.position.x), static_cast<double>(c.position.y),
                  static_cast<double>(c.position.z), yawDeg, static_cast<double>(c.speedMps) * 3.6,
                  static_cast<double>(c.steerInput), static_cast<double>(c.throttle), static_cast<double>(c.brake),
                  static_cast<int>(zone.size()), zone.data(), c.gear, sim.laps().lap(), sim.laps().lapTime(t),
                  sim.trackStatus().onTrack ? 1 : 0);
    return buf;
}

TelemetryWriter::TelemetryWriter(std::ostream& out, double intervalS, double dtS) : out_(&out) {
    if (intervalS > 0.0 && dtS > 0.0)
        everyTicks_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(intervalS / dtS)));
}

void TelemetryWriter::writeHeader() { *out_ << kTelemetryHeader << '\n'; }

void TelemetryWriter::record(const Simulation& sim) {
    if (sim.tick() % everyTicks_ != 0) return;
    *out_ << telemetryRow(sim) << '\n';
    ++rows_;
}

}  // namespace hd
