#include "sim/Telemetry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace hd {

namespace {

// Per-tick telemetry was a third of a headless drive's time when rows went through snprintf and a
// temporary std::string (format parsing, locale look-ups and printf's multi-precision arithmetic on
// every number). formatFixed prints the same characters from a scaled integer, and a row goes to the
// stream as one unformatted write.

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

class RowBuilder {
public:
    void fixed(double v, int decimals) {
        end_ = formatFixed(end_, buf_ + sizeof buf_, v, decimals);
        comma();
    }
    void integer(int v) {
        end_ = std::to_chars(end_, buf_ + sizeof buf_, v).ptr;
        comma();
    }
    void text(std::string_view s) {
        std::memcpy(end_, s.data(), s.size());
        end_ += s.size();
        comma();
    }
    /// The row with its newline (which replaces the comma after the last column).
    std::string_view line() {
        end_[-1] = '\n';
        return {buf_, static_cast<std::size_t>(end_ - buf_)};
    }

private:
    void comma() { *end_++ = ','; }
    // 14 columns. The widest a column can be is a float in fixed notation (FLT_MAX has 39 digits, so with
    // sign, point and 4 decimals 45 characters); the times are doubles but bounded by the drive's length.
    // 14 * 48 fits with room to spare.
    char buf_[1024];
    char* end_ = buf_;
};

void buildRow(RowBuilder& r, const Simulation& sim) {
    const CarState& c = sim.car();
    const double t = sim.time();
    const double yawDeg = static_cast<double>(c.yawRad) * 180.0 / std::numbers::pi;
    r.fixed(t, 4);
    r.fixed(static_cast<double>(c.position.x), 4);
    r.fixed(static_cast<double>(c.position.y), 4);
    r.fixed(static_cast<double>(c.position.z), 4);
    r.fixed(yawDeg, 3);
    r.fixed(static_cast<double>(c.speedMps) * 3.6, 3);
    r.fixed(static_cast<double>(c.steerInput), 4);
    r.fixed(static_cast<double>(c.throttle), 4);
    r.fixed(static_cast<double>(c.brake), 4);
    r.text(toString(sim.appliedControls().zone));
    r.integer(c.gear);
    r.integer(sim.laps().lap());
    r.fixed(sim.laps().lapTime(t), 4);
    r.integer(sim.trackStatus().onTrack ? 1 : 0);
}

}  // namespace

char* formatFixed(char* first, char* last, double v, int decimals) {
    if (decimals >= 0 && decimals <= 9 && std::isfinite(v)) {
        const double a = std::fabs(v);
        // a * 10^d is rounded once (10^d is exact), so it is within half an ulp of the exact product, at
        // most scaled * 2^-53. Rounding it to an integer gives printf's digits unless a half-integer lies
        // within that error of it: those ties and near-ties (and values too large for the integer path)
        // go to std::to_chars, which rounds the exact binary value as printf does.
        const double scaled = a * kPow10[decimals];
        if (scaled < 0x1p53) {
            const double whole = std::floor(scaled);
            const double frac = scaled - whole;  // exact: both lie in the same binade or below
            if (std::fabs(frac - 0.5) > scaled * 0x1p-51 && last - first >= 40) {
                // The digits of n from the right, the point before its last `decimals`.
                auto n = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1u : 0u);
                char tmp[32];
                char* p = tmp + sizeof tmp;
                for (int i = 0; i < decimals; ++i, n /= 10) *--p = static_cast<char>('0' + n % 10);
                if (decimals > 0) *--p = '.';
                do {
                    *--p = static_cast<char>('0' + n % 10);
                    n /= 10;
                } while (n != 0);
                if (std::signbit(v)) *--p = '-';
                const auto size = static_cast<std::size_t>(tmp + sizeof tmp - p);
                std::memcpy(first, p, size);
                return first + size;
            }
        }
    }
    return std::to_chars(first, last, v, std::chars_format::fixed, decimals).ptr;
}

std::string telemetryRow(const Simulation& sim) {
    RowBuilder r;
    buildRow(r, sim);
    const std::string_view line = r.line();
    return std::string(line.substr(0, line.size() - 1));
}

TelemetryWriter::TelemetryWriter(std::ostream& out, double intervalS, double dtS) : out_(&out) {
    if (intervalS > 0.0 && dtS > 0.0)
        everyTicks_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(intervalS / dtS)));
}

void TelemetryWriter::writeHeader() { *out_ << kTelemetryHeader << '\n'; }

void TelemetryWriter::record(const Simulation& sim) {
    if (sim.tick() % everyTicks_ != 0) return;
    RowBuilder r;
    buildRow(r, sim);
    // One unformatted write of a stack buffer: no temporary string, no per-row stream formatting.
    const std::string_view line = r.line();
    out_->write(line.data(), static_cast<std::streamsize>(line.size()));
    ++rows_;
}

}  // namespace hd
