#pragma once
// Telemetry: one CSV row per tick (or per interval) of a drive, for plots, regression checks and the
// determinism test. Columns, exactly:
//
//   t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,gear,lap,lap_time_s,on_track
//
// t: simulated time, s. x, y, z: chassis centre of mass, world frame, m (+Y up; see CarState.h).
// yaw_deg: heading, degrees, 0 = facing +Z, +90 = facing +X. speed_kmh: signed forward speed.
// steer: applied steer input -1 (left) .. 1 (right) after the steering-rate limit. throttle, brake:
// applied pedals 0..1 (after pedal-zone logic). zone: pedal zone name. gear: -1 reverse, 1..6.
// lap: lap in progress (0 before the first crossing of the line). lap_time_s: time into that lap.
// on_track: 1 while at least one wheel is on asphalt or kerb.

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

#include "sim/Simulation.h"

namespace hd {

inline constexpr std::string_view kTelemetryHeader =
    "t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,gear,lap,lap_time_s,on_track";

/// One CSV row (no newline) for the simulation's current state. Fixed decimals, so equal states give
/// byte-identical text.
std::string telemetryRow(const Simulation& sim);

/// Writes v with `decimals` (0..17) digits after the point into [first, last) and returns the end: the
/// same characters as printf("%.*f", decimals, v) in the C locale ("-0.0000" for -0.00001, "inf", "nan"),
/// without printf's cost. The caller leaves room (at most 330 characters for any double; 46 for a float).
char* formatFixed(char* first, char* last, double v, int decimals);

class TelemetryWriter {
public:
    /// Writes to `out` (which must outlive the writer). intervalS: seconds between rows, 0 = every tick;
    /// rounded to whole ticks of dtS.
    TelemetryWriter(std::ostream& out, double intervalS, double dtS);

    /// Writes the header row.
    void writeHeader();
    /// Writes a row for the current state if its tick is due (tick 0 always is).
    void record(const Simulation& sim);
    std::uint64_t rowsWritten() const { return rows_; }

private:
    std::ostream* out_;
    std::uint64_t everyTicks_ = 1;
    std::uint64_t rows_ = 0;
};

}  // namespace hd
