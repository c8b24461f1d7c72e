#include "app/MotionRecording.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tracker/CsvFields.h"

namespace hd {

namespace {

// Longer lines are damage: the longest record (a motion frame) is about 400 characters.
constexpr std::size_t kMaxLineLength = 4096;
// 2^40 ticks is over 145 years at 240 Hz: anything above is damage, not a drive.
constexpr std::uint64_t kMaxTick = std::uint64_t{1} << 40;
constexpr std::size_t kMotionFields = 4 + 8 * kAllParts.size();

template <typename T>
bool parseWhole(std::string_view s, T& out) {
    if (s.empty()) return false;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc{} && p == s.data() + s.size();
}

/// A finite number in [lo, hi]; from_chars also reads "nan" and "inf", which are refused here.
template <typename T>
bool parseIn(std::string_view s, T lo, T hi, T& out) {
    T v{};
    if (!parseWhole(s, v) || !std::isfinite(v) || v < lo || v > hi) return false;
    out = v;
    return true;
}

bool parseTick(std::string_view s, std::uint64_t& out) {
    std::uint64_t v = 0;
    if (!parseWhole(s, v) || v > kMaxTick) return false;
    out = v;
    return true;
}

std::string quoted(std::string_view s) {
    // Enough to recognise the value in a one-line message, without echoing a whole damaged line.
    constexpr std::size_t kShown = 24;
    std::string out = "'";
    for (char c : s.substr(0, kShown)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    if (s.size() > kShown) out += "...";
    return out + "'";
}

template <typename T>
void appendNumber(std::string& out, T v) {
    // Shortest text that reads back as exactly the same value, so a replay steps the same bits.
    char buf[64];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ec == std::errc{} ? p : buf);
}

/// Parses one record after the header; returns an empty string or what is wrong with it.
class RecordParser {
public:
    explicit RecordParser(MotionRecording& r) : r_(r) {}

    std::string parse(const std::vector<std::string_view>& f) {
        const std::string_view kind = f[0];
        if (ended_) return "nothing may follow the end record";
        if (kind == "controls") return controls(f);
        if (kind == "motion") return motion(f);
        if (kind == "reset") return reset(f);
        if (kind == "end") return end(f);
        if (kind == "header") return "a header record after the first data record";
        return "unknown record " + quoted(kind) + " (expected motion, controls, reset or end)";
    }

    /// Ticks known exactly from the good records so far (see MotionRecording::playableTicks).
    std::uint64_t playable() const { return lastIsControls_ ? lastTick_ + 1 : lastTick_; }
    bool ended() const { return ended_; }
    /// The end record's tick count (0 before it).
    std::uint64_t endTicks() const { return endTicks_; }

private:
    std::string tickField(std::string_view s, std::uint64_t& tick) {
        if (!parseTick(s, tick)) return "field 'tick': expected a whole number 0.." + std::to_string(kMaxTick) + ", got " + quoted(s);
        if (tick < lastTick_) return "field 'tick': " + std::to_string(tick) + " goes back before tick " + std::to_string(lastTick_);
        return {};
    }

    void accept(std::uint64_t tick, bool isControls) {
        lastTick_ = tick;
        lastIsControls_ = isControls;
    }

    std::string controls(const std::vector<std::string_view>& f) {
        if (f.size() != 7) return "controls: expected 7 fields (controls,tick,steer,throttle,brake,reverse,zone), got " + std::to_string(f.size());
        RecordedControls rc;
        if (auto e = tickField(f[1], rc.tick); !e.empty()) return e;
        if (lastIsControls_ && rc.tick == lastTick_) return "field 'tick': a second controls record for tick " + std::to_string(rc.tick);
        Controls& c = rc.controls;
        if (!parseIn(f[2], -1.0f, 1.0f, c.steer)) return "field 'steer': expected a finite number in -1..1, got " + quoted(f[2]);
        if (!parseIn(f[3], 0.0f, 1.0f, c.throttle)) return "field 'throttle': expected a finite number in 0..1, got " + quoted(f[3]);
        if (!parseIn(f[4], 0.0f, 1.0f, c.brake)) return "field 'brake': expected a finite number in 0..1, got " + quoted(f[4]);
        if (f[5] != "0" && f[5] != "1") return "field 'reverse': expected 0 or 1, got " + quoted(f[5]);
        c.reverse = f[5] == "1";
        const auto zone = parsePedalZone(f[6]);
        if (!zone) return "field 'zone': expected none, forward, neutral, brake or reverse, got " + quoted(f[6]);
        c.zone = *zone;
        c.tick = static_cast<std::uint32_t>(rc.tick);
        r_.controls.push_back(rc);
        accept(rc.tick, true);
        return {};
    }

    std::string motion(const std::vector<std::string_view>& f) {
        if (f.size() != kMotionFields)
            return "motion: expected " + std::to_string(kMotionFields) + " fields, got " + std::to_string(f.size());
        RecordedMotion rm;
        if (auto e = tickField(f[1], rm.tick); !e.empty()) return e;
        MotionFrame& m = rm.motion;
        if (!parseIn<std::int64_t>(f[2], 0, std::numeric_limits<std::int64_t>::max() / 2, m.frameIndex))
            return "field 'frame': expected a non-negative whole number, got " + quoted(f[2]);
        if (!parseIn(f[3], 0.0, 1e9, m.timeS)) return "field 'time_s': expected a finite number of seconds 0..1e9, got " + quoted(f[3]);
        // Frame indices and times are the source's and are not checked for order: a camera's
        // clock may step back, and nothing in a replay depends on them.
        std::size_t i = 4;
        for (PartId id : kAllParts) {
            PartEstimate& p = m[id];
            p.part = id;
            const std::string part(toString(id));
            auto bad = [&](const char* field, const char* expected) {
                return "field '" + part + "." + field + "': expected " + expected + ", got " + quoted(f[i]);
            };
            const auto state = parseTrackState(f[i]);
            if (!state) return bad("state", "tracking, occluded or lost");
            p.state = *state;
            ++i;
            if (!parseIn(f[i], -1e5f, 1e5f, p.x)) return bad("x_px", "a finite number of pixels, |x| <= 1e5");
            ++i;
            if (!parseIn(f[i], -1e5f, 1e5f, p.y)) return bad("y_px", "a finite number of pixels, |y| <= 1e5");
            ++i;
            if (!parseIn(f[i], 0.0f, 1e5f, p.radius)) return bad("radius_px", "a finite number of pixels 0..1e5");
            ++i;
            if (!parseIn(f[i], 0.0f, 1e3f, p.z)) return bad("z", "a finite number 0..1000");
            ++i;
            if (!parseIn(f[i], 0.0f, 1.0f, p.confidence)) return bad("confidence", "a finite number 0..1");
            ++i;
            const auto shape = parseHandShape(f[i]);
            if (!shape) return bad("shape", "open, fist or unknown");
            p.shape = *shape;
            ++i;
            if (!parseIn(f[i], -360.0f, 360.0f, p.rollDeg)) return bad("roll_deg", "a finite number of degrees -360..360");
            ++i;
        }
        r_.motion.push_back(std::move(rm));
        accept(r_.motion.back().tick, false);
        return {};
    }

    std::string reset(const std::vector<std::string_view>& f) {
        if (f.size() != 2) return "reset: expected 2 fields (reset,tick), got " + std::to_string(f.size());
        std::uint64_t tick = 0;
        if (auto e = tickField(f[1], tick); !e.empty()) return e;
        // A reset happens before its tick's step, so it cannot follow that tick's controls.
        if (lastIsControls_ && tick == lastTick_) return "field 'tick': a reset after tick " + std::to_string(tick) + "'s controls";
        r_.resets.push_back(tick);
        accept(tick, false);
        return {};
    }

    std::string end(const std::vector<std::string_view>& f) {
        if (f.size() != 4) return "end: expected 4 fields (end,ticks,motion_records,controls_records), got " + std::to_string(f.size());
        std::uint64_t ticks = 0, motion = 0, controls = 0;
        if (!parseTick(f[1], ticks)) return "field 'ticks': expected a whole number, got " + quoted(f[1]);
        if (ticks < playable()) return "field 'ticks': " + std::to_string(ticks) + " is before the last record's tick";
        if (!parseTick(f[2], motion) || !parseTick(f[3], controls)) return "end: expected whole-number record counts";
        if (motion != r_.motion.size() || controls != r_.controls.size())
            return "end: the file holds " + std::to_string(r_.motion.size()) + " motion and " + std::to_string(r_.controls.size()) +
                   " controls records, the end record says " + std::to_string(motion) + " and " + std::to_string(controls) +
                   " (records lost?)";
        ended_ = true;
        endTicks_ = ticks;
        return {};
    }

    MotionRecording& r_;
    std::uint64_t endTicks_ = 0;
    std::uint64_t lastTick_ = 0;
    bool lastIsControls_ = false;
    bool ended_ = false;
};

std::string headerField(MotionRecordingHeader& h, std::string_view key, std::string_view value) {
    if (key == "track") {
        if (value.empty()) return "header 'track': expected a track name";
        h.track = value;
    } else if (key == "car") {
        h.car = value;
    } else if (key == "tick_hz") {
        if (!parseIn(value, 60.0, 1000.0, h.tickRateHz)) return "header 'tick_hz': expected a number 60..1000, got " + quoted(value);
    } else if (key == "pipeline_delay_s") {
        double d = 0.0;
        if (value.empty()) h.pipelineDelayS.reset();
        else if (!parseIn(value, 0.0, 1.0, d)) return "header 'pipeline_delay_s': expected seconds 0..1 or empty, got " + quoted(value);
        else h.pipelineDelayS = d;
    } else if (key == "input") {
        h.input = value;
    } else if (key == "mode") {
        if (value != "deterministic" && value != "live") return "header 'mode': expected deterministic or live, got " + quoted(value);
        h.mode = value;
    } else if (key == "command") {
        h.command = value;
    } else {
        return "unknown header " + quoted(key) + " (expected track, car, tick_hz, pipeline_delay_s, input, mode or command)";
    }
    return {};
}

}  // namespace

std::optional<MotionRecording> parseMotionRecording(std::string_view text, std::string_view sourceName, std::string* error) {
    const std::string name(sourceName);
    auto fatal = [&](int line, const std::string& why) -> std::optional<MotionRecording> {
        if (error) *error = name + ": line " + std::to_string(line) + ": " + why;
        return std::nullopt;
    };
    const std::string expectedMagic = std::string(kMotionRecordingMagic) + "," + std::to_string(kMotionRecordingVersion);
    if (text.empty()) return fatal(1, "empty file, expected '" + expectedMagic + "'");

    MotionRecording r;
    RecordParser records(r);
    bool inHeader = true;
    bool sawTrack = false, sawHz = false, sawMode = false;
    std::vector<std::string> seenKeys;
    int lineNo = 0;
    std::size_t pos = 0;
    auto damaged = [&](const std::string& why) {
        r.damage = "line " + std::to_string(lineNo) + ": " + why;
        r.damageLine = lineNo;
    };
    while (pos < text.size()) {
        ++lineNo;
        const std::size_t nl = text.find('\n', pos);
        const bool cut = nl == std::string_view::npos;
        std::string_view line = text.substr(pos, cut ? std::string_view::npos : nl - pos);
        pos = cut ? text.size() : nl + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

        if (lineNo == 1) {
            if (line == expectedMagic) {
                if (cut) return fatal(1, "the file ends inside the header (expected records)");
                continue;
            }
            const std::string magicComma = std::string(kMotionRecordingMagic) + ",";
            if (line.substr(0, magicComma.size()) == magicComma && !cut)
                return fatal(1, "format version " + quoted(line.substr(magicComma.size())) + " is not supported (this build reads version " +
                                    std::to_string(kMotionRecordingVersion) + ")");
            return fatal(1, "expected '" + expectedMagic + "' (not a motion recording)");
        }
        if (cut) {
            // The writer ends every record with a newline: a last line without one was cut short,
            // and even if it parses it may have lost digits.
            if (inHeader) return fatal(lineNo, "the file ends inside the header (expected records)");
            damaged("the line is cut short (no newline at its end)");
            break;
        }
        if (line.size() > kMaxLineLength) {
            if (inHeader) return fatal(lineNo, "line longer than " + std::to_string(kMaxLineLength) + " characters");
            damaged("line longer than " + std::to_string(kMaxLineLength) + " characters");
            break;
        }
        if (line.empty() || line.front() == '#') continue;

        if (inHeader && line.substr(0, 7) == "header,") {
            const std::string_view rest = line.substr(7);
            const std::size_t comma = rest.find(',');
            if (comma == std::string_view::npos) return fatal(lineNo, "header: expected header,KEY,VALUE");
            const std::string_view key = rest.substr(0, comma), value = rest.substr(comma + 1);
            for (const auto& k : seenKeys)
                if (k == key) return fatal(lineNo, "header " + quoted(key) + " given twice");
            seenKeys.emplace_back(key);
            if (auto e = headerField(r.header, key, value); !e.empty()) return fatal(lineNo, e);
            sawTrack = sawTrack || key == "track";
            sawHz = sawHz || key == "tick_hz";
            sawMode = sawMode || key == "mode";
            continue;
        }
        if (inHeader) {
            if (!sawTrack || !sawHz || !sawMode) return fatal(lineNo, "the header lacks track, tick_hz or mode");
            inHeader = false;
        }
        const auto fields = splitCommas(line);
        if (auto e = records.parse(fields); !e.empty()) {
            damaged(e);
            break;
        }
    }
    if (inHeader) return fatal(lineNo + 1, "the file ends inside the header (expected records)");
    if (records.ended()) {
        r.playableTicks = records.endTicks();
        r.complete = r.damage.empty();
    } else {
        r.playableTicks = records.playable();
        if (r.damage.empty()) {
            lineNo += 1;
            damaged("the file ends without its end record (cut short?)");
        }
    }
    return r;
}

std::string damageMessage(const MotionRecording& r, std::string_view sourceName) {
    char played[64];
    std::snprintf(played, sizeof played, "%.2f", static_cast<double>(r.playableTicks) / r.header.tickRateHz);
    return std::string(sourceName) + ": " + r.damage + " (stopped here, played " + played + " s)";
}

std::string formatRecordingHeader(const MotionRecordingHeader& h) {
    std::string out = std::string(kMotionRecordingMagic) + "," + std::to_string(kMotionRecordingVersion) + "\n";
    auto field = [&](const char* key, std::string_view value) {
        out += "header,";
        out += key;
        out += ',';
        out += value;
        out += '\n';
    };
    field("track", h.track);
    field("car", h.car);
    std::string hz;
    appendNumber(hz, h.tickRateHz);
    field("tick_hz", hz);
    std::string delay;
    if (h.pipelineDelayS) appendNumber(delay, *h.pipelineDelayS);
    field("pipeline_delay_s", delay);
    field("input", h.input);
    field("mode", h.mode);
    field("command", h.command);
    return out;
}

std::string formatMotionRecord(std::uint64_t tick, const MotionFrame& m) {
    std::string out = "motion,";
    appendNumber(out, tick);
    out += ',';
    appendNumber(out, m.frameIndex);
    out += ',';
    appendNumber(out, m.timeS);
    for (PartId id : kAllParts) {
        const PartEstimate& p = m[id];
        out += ',';
        out += toString(p.state);
        for (float v : {p.x, p.y, p.radius, p.z, p.confidence}) {
            out += ',';
            appendNumber(out, v);
        }
        out += ',';
        out += toString(p.shape);
        out += ',';
        appendNumber(out, p.rollDeg);
    }
    out += '\n';
    return out;
}

std::string formatControlsRecord(std::uint64_t tick, const Controls& c) {
    std::string out = "controls,";
    appendNumber(out, tick);
    for (float v : {c.steer, c.throttle, c.brake}) {
        out += ',';
        appendNumber(out, v);
    }
    out += c.reverse ? ",1," : ",0,";
    out += toString(c.zone);
    out += '\n';
    return out;
}

std::string formatResetRecord(std::uint64_t tick) {
    std::string out = "reset,";
    appendNumber(out, tick);
    return out + "\n";
}

std::string formatEndRecord(std::uint64_t ticks, std::uint64_t motionRecords, std::uint64_t controlsRecords) {
    std::string out = "end,";
    appendNumber(out, ticks);
    out += ',';
    appendNumber(out, motionRecords);
    out += ',';
    appendNumber(out, controlsRecords);
    return out + "\n";
}

}  // namespace hd
