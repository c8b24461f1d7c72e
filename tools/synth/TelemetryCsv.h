#pragma once
// TelemetryCsv: reads back a drive's telemetry (sim/Telemetry.h, as `handdrive drive --telemetry`
// writes it) for the generator to perform: per row the time, the car's speed and the controls that
// were applied. Columns are found by name in the header, so extra or reordered columns are fine.

#include <expected>
#include <istream>
#include <string>
#include <vector>

#include "sim/Controls.h"

namespace hd::synth {

/// One telemetry row, what a performer needs of it.
struct TelemetrySample {
    double timeS = 0.0;     ///< simulated time, s (column t)
    float speedMps = 0.0f;  ///< signed forward speed, m/s (column speed_kmh / 3.6)
    /// steer, throttle, brake and zone as applied; reverse from gear -1 (if there is a gear column).
    Controls controls;
};

/// Parses telemetry text; `name` (the file) starts every error. Errors are one line naming the
/// file, the line (1 = header) and the column that is wrong or missing. Rows must be in time order;
/// at least one row is needed. Values out of range are kept (DriverIntent clamps them); NaN and
/// infinities are errors.
std::expected<std::vector<TelemetrySample>, std::string> parseTelemetryCsv(std::istream& in, const std::string& name);

/// Reads and parses the file at `path`.
std::expected<std::vector<TelemetrySample>, std::string> readTelemetryCsv(const std::string& path);

/// The drive at time `t`, s: steer, throttle, brake and speed interpolated linearly between the
/// rows around t, the zone and reverse held from the row at or before t; the first row before it,
/// the last after it. `drive` must not be empty.
TelemetrySample sampleAt(const std::vector<TelemetrySample>& drive, double t);

}  // namespace hd::synth
