#include "tracker/MotionCsv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <cstdio>
#include <fstream>
#include <istream>
#include <ostream>
#include <string_view>

#include "tracker/CsvFields.h"

namespace hd {

namespace {

std::string fmt(double v, int decimals) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// The whole field as a number; from_chars also reads "nan" and "inf", which no writer of this format
// produces, so they are refused like a number that overflows.
template <typename T>
bool parseNumber(std::string_view s, T& out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if constexpr (std::is_floating_point_v<T>)
        if (!std::isfinite(out)) return false;
    return ec == std::errc{} && p == s.data() + s.size();
}

}  // namespace


void writeMotionCsvHeader(std::ostream& out) { out << kMotionCsvHeader << '\n'; }

void writeMotionCsvRows(std::ostream& out, const MotionFrame& frame) {
    for (PartId id : kAllParts) {
        const PartEstimate& p = frame[id];
        const bool isFace = id == PartId::Face;
        out << frame.frameIndex << ',' << fmt(frame.timeS, 6) << ',' << toString(id) << ',' << fmt(p.x, 2) << ','
            << fmt(p.y, 2) << ',' << fmt(p.z, 4) << ',' << fmt(p.radius, 2) << ',' << toString(p.state) << ','
            << (isFace ? std::string_view{} : toString(p.shape)) << ',' << (isFace ? fmt(p.rollDeg, 2) : std::string{})
            << '\n';
    }
}

std::expected<std::vector<MotionFrame>, std::string> readMotionCsv(std::istream& in, const std::string& name) {
    std::vector<MotionFrame> frames;
    std::array<bool, 3> seenInFrame{};  // which parts the current frame has had a row for
    std::string line;
    int lineNo = 0;
    auto fail = [&](const std::string& why) {
        return std::unexpected(name + ":" + std::to_string(lineNo) + ": " + why);
    };
    if (!std::getline(in, line)) return std::unexpected(name + ": empty file, expected the header '" + kMotionCsvHeader + "'");
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line != kMotionCsvHeader) return fail(std::string("expected the header '") + kMotionCsvHeader + "'");

    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const auto f = splitCommas(line);
        if (f.size() != 10) return fail("expected 10 comma-separated fields, got " + std::to_string(f.size()));
        std::int64_t frameIndex = 0;
        double timeS = 0.0;
        if (!parseNumber(f[0], frameIndex) || frameIndex < 0) return fail("field 'frame': expected a non-negative integer");
        if (!parseNumber(f[1], timeS)) return fail("field 'time_s': expected a finite number");
        const auto part = parsePartId(f[2]);
        if (!part) return fail("field 'part': expected right_hand, left_hand or face");
        PartEstimate p;
        p.part = *part;
        if (!parseNumber(f[3], p.x)) return fail("field 'x_px': expected a finite number");
        if (!parseNumber(f[4], p.y)) return fail("field 'y_px': expected a finite number");
        if (!parseNumber(f[5], p.z)) return fail("field 'z': expected a finite number");
        if (!parseNumber(f[6], p.radius)) return fail("field 'radius_px': expected a finite number");
        const auto state = parseTrackState(f[7]);
        if (!state) return fail("field 'state': expected tracking, occluded or lost");
        p.state = *state;
        if (*part == PartId::Face) {
            if (!f[8].empty()) return fail("field 'shape': expected empty for the face");
            if (!f[9].empty() && !parseNumber(f[9], p.rollDeg)) return fail("field 'roll_deg': expected a finite number");
        } else {
            const auto shape = parseHandShape(f[8]);
            if (!shape) return fail("field 'shape': expected open, fist or unknown");
            p.shape = *shape;
        }
        if (frames.empty() || frames.back().frameIndex != frameIndex) {
            if (!frames.empty() && frameIndex < frames.back().frameIndex)
                return fail("field 'frame': frames must not go backwards");
            MotionFrame mf;
            mf.frameIndex = frameIndex;
            mf.timeS = timeS;
            for (PartId id : kAllParts) mf[id].part = id;
            frames.push_back(mf);
            seenInFrame = {};
        } else if (seenInFrame[static_cast<std::size_t>(*part)]) {
            // A repeated row would silently replace the first, like a duplicated JSON key.
            return fail("field 'part': a second " + std::string(toString(*part)) + " row for frame " +
                        std::to_string(frameIndex) + " (expected one row per part and frame)");
        }
        seenInFrame[static_cast<std::size_t>(*part)] = true;
        frames.back()[*part] = p;
    }
    return frames;
}

std::expected<std::vector<MotionFrame>, std::string> readMotionCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::unexpected(path + ": cannot open for reading");
    return readMotionCsv(in, path);
}

}  // namespace hd
