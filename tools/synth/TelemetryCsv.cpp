#include "tools/synth/TelemetryCsv.h"

#include "common/Printable.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <limits>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>

namespace hd::synth {

namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) return out;
        start = comma + 1;
    }
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// The columns the performer reads; gear is optional (reverse only).
enum Column { kT, kSpeed, kSteer, kThrottle, kBrake, kZone, kGear, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kNames = {"t",     "speed_kmh", "steer", "throttle",
                                                               "brake", "zone",      "gear"};

}  // namespace

std::expected<std::vector<TelemetrySample>, std::string> parseTelemetryCsv(std::istream& in, const std::string& name) {
    std::string line;
    if (!std::getline(in, line) || trimmed(line).empty())
        return std::unexpected(name + ": empty (expected a telemetry CSV from `handdrive drive --telemetry`, header " +
                               "t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,...)");
    std::array<std::optional<std::size_t>, kColumnCount> at{};
    const auto header = splitFields(line);
    for (std::size_t i = 0; i < header.size(); ++i)
        for (int c = 0; c < kColumnCount; ++c)
            if (trimmed(header[i]) == kNames[c]) {
                // Which of two 'steer' columns is meant cannot be known: refuse, as a repeated JSON key.
                if (at[c])
                    return std::unexpected(name + ":1: column '" + std::string(kNames[c]) + "' appears twice in the header " +
                                           "(columns " + std::to_string(*at[c] + 1) + " and " + std::to_string(i + 1) +
                                           "; expected each column once)");
                at[c] = i;
            }
    for (int c = 0; c < kGear; ++c)
        if (!at[c])
            return std::unexpected(name + ":1: no '" + std::string(kNames[c]) +
                                   "' column in the header (expected a telemetry " +
                                   "CSV from `handdrive drive --telemetry`)");
    std::size_t needed = 0;
    for (const auto& c : at) needed = std::max(needed, c.value_or(0));

    std::vector<TelemetrySample> rows;
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (trimmed(line).empty()) continue;
        const auto fields = splitFields(line);
        const std::string where = name + ":" + std::to_string(lineNo) + ": column ";
        if (fields.size() <= needed) {
            for (int c = 0; c < kColumnCount; ++c)
                if (at[c] && *at[c] >= fields.size())
                    return std::unexpected(where + std::to_string(*at[c] + 1) + " (" + std::string(kNames[c]) +
                                           ") is missing: the row has " + std::to_string(fields.size()) +
                                           " fields, the header " + std::to_string(header.size()));
        }
        const auto number = [&](Column c) -> std::expected<double, std::string> {
            const std::string_view text = trimmed(fields[*at[c]]);
            double v = 0.0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            const std::string col = where + std::to_string(*at[c] + 1) + " (" + std::string(kNames[c]) + ")";
            if (text.empty()) return std::unexpected(col + " is empty: expected a number");
            if (ec == std::errc::result_out_of_range && end == text.data() + text.size())
                return std::unexpected(col + ": '" + printable(text) + "' does not fit a double (expected a finite number)");
            if (ec != std::errc() || end != text.data() + text.size())
                return std::unexpected(col + ": '" + printable(text) + "' is not a number");
            if (!std::isfinite(v))
                return std::unexpected(col + ": '" + printable(text) + "': expected a finite number");
            // Every column but t is kept as a float: 1e40 is a finite double but an infinite float
            // (found by tests/fuzz/telemetry_csv).
            if (c != kT && std::abs(v) > static_cast<double>(std::numeric_limits<float>::max()))
                return std::unexpected(col + ": '" + printable(text) + "' does not fit a float (expected a finite number)");
            return v;
        };
        TelemetrySample s;
        std::array<double, kZone> v{};
        for (int c = 0; c < kZone; ++c) {
            auto n = number(static_cast<Column>(c));
            if (!n) return std::unexpected(n.error());
            v[c] = *n;
        }
        s.timeS = v[kT];
        s.speedMps = static_cast<float>(v[kSpeed] / 3.6);
        s.controls.steer = static_cast<float>(v[kSteer]);
        s.controls.throttle = static_cast<float>(v[kThrottle]);
        s.controls.brake = static_cast<float>(v[kBrake]);
        const std::string_view zoneText = trimmed(fields[*at[kZone]]);
        const auto zone = parsePedalZone(zoneText);
        if (!zone)
            return std::unexpected(where + std::to_string(*at[kZone] + 1) + " (zone): '" + printable(zoneText) +
                                   "': expected none, forward, neutral, brake or reverse");
        s.controls.zone = *zone;
        if (at[kGear]) {
            auto gear = number(kGear);
            if (!gear) return std::unexpected(gear.error());
            s.controls.reverse = *gear < 0.0;
        }
        if (!rows.empty() && s.timeS < rows.back().timeS)
            return std::unexpected(where + std::to_string(*at[kT] + 1) + " (t): time " +
                                   printable(trimmed(fields[*at[kT]])) +
                                   " is before the previous row's (expected rows in time order)");
        rows.push_back(s);
    }
    if (in.bad()) return std::unexpected(name + ": read error after line " + std::to_string(lineNo));
    if (rows.empty()) return std::unexpected(name + ": no rows after the header (expected at least one)");
    return rows;
}

std::expected<std::vector<TelemetrySample>, std::string> readTelemetryCsv(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return std::unexpected(path + ": cannot open (expected a telemetry CSV from `handdrive drive --telemetry`)");
    return parseTelemetryCsv(in, path);
}

TelemetrySample sampleAt(const std::vector<TelemetrySample>& drive, double t) {
    const auto after =
        std::upper_bound(drive.begin(), drive.end(), t, [](double x, const TelemetrySample& s) { return x < s.timeS; });
    if (after == drive.begin()) return drive.front();
    if (after == drive.end()) return drive.back();
    const TelemetrySample& a = *(after - 1);
    const TelemetrySample& b = *after;
    TelemetrySample s = a;  // zone, reverse held
    const double span = b.timeS - a.timeS;
    const float u = span > 0.0 ? static_cast<float>((t - a.timeS) / span) : 0.0f;
    const auto lerp = [u](float x, float y) { return x + (y - x) * u; };
    s.timeS = t;
    s.speedMps = lerp(a.speedMps, b.speedMps);
    s.controls.steer = lerp(a.controls.steer, b.controls.steer);
    s.controls.throttle = lerp(a.controls.throttle, b.controls.throttle);
    s.controls.brake = lerp(a.controls.brake, b.controls.brake);
    return s;
}

}  // namespace hd::synth
