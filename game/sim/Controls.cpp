#include "sim/Controls.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hd {

namespace {

constexpr PedalZone kAllZones[] = {PedalZone::None, PedalZone::Forward, PedalZone::Neutral, PedalZone::Brake,
                                   PedalZone::Reverse};

float clampFinite(float v, float lo, float hi) { return std::isfinite(v) ? std::clamp(v, lo, hi) : 0.0f; }

// Shortest text that parses back to the same float ("%.9g" is always enough for binary32).
std::string formatFloat(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
}

}  // namespace

std::string_view toString(PedalZone zone) {
    switch (zone) {
        case PedalZone::None: return "none";
        case PedalZone::Forward: return "forward";
        case PedalZone::Neutral: return "neutral";
        case PedalZone::Brake: return "brake";
        case PedalZone::Reverse: return "reverse";
    }
    return "none";
}

std::optional<PedalZone> parsePedalZone(std::string_view name) {
    for (PedalZone z : kAllZones)
        if (toString(z) == name) return z;
    return std::nullopt;
}

Controls sanitized(const Controls& c) {
    Controls out = c;
    out.steer = clampFinite(c.steer, -1.0f, 1.0f);
    out.throttle = clampFinite(c.throttle, 0.0f, 1.0f);
    out.brake = clampFinite(c.brake, 0.0f, 1.0f);
    if (std::find(std::begin(kAllZones), std::end(kAllZones), c.zone) == std::end(kAllZones)) out.zone = PedalZone::None;
    return out;
}

bool isValid(const Controls& c) { return sanitized(c) == c; }

std::string serialize(const Controls& c) {
    std::string s = "tick=" + std::to_string(c.tick);
    s += " steer=" + formatFloat(c.steer);
    s += " throttle=" + formatFloat(c.throttle);
    s += " brake=" + formatFloat(c.brake);
    s += c.reverse ? " reverse=1" : " reverse=0";
    s += " zone=";
    s += toString(c.zone);
    return s;
}

std::optional<Controls> deserialize(std::string_view text, std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<Controls> {
        if (error) *error = why;
        return std::nullopt;
    };
    Controls c;
    std::istringstream in{std::string(text)};
    std::string token;
    int seen = 0;
    std::string keys;  // the keys read so far, space-separated, to refuse one given twice
    while (in >> token) {
        const auto eq = token.find('=');
        if (eq == std::string::npos) return fail("expected key=value, got '" + token + "'");
        const std::string key = token.substr(0, eq);
        const std::string value = token.substr(eq + 1);
        if ((" " + keys + " ").find(" " + key + " ") != std::string::npos)
            return fail("key '" + key + "' appears twice (expected each of tick steer throttle brake reverse zone once)");
        keys += (keys.empty() ? "" : " ") + key;
        const char* first = value.data();
        const char* last = value.data() + value.size();
        auto parseFloat = [&](float& out) {
            // std::from_chars for float is available in GCC 11+. It reads "nan" and "inf" too, which
            // no driver produces: a record with them is corrupt, not a request for NaN steering.
            auto [p, ec] = std::from_chars(first, last, out);
            return ec == std::errc{} && p == last && std::isfinite(out);
        };
        bool ok = true;
        if (key == "tick") {
            auto [p, ec] = std::from_chars(first, last, c.tick);
            ok = ec == std::errc{} && p == last;
        } else if (key == "steer") ok = parseFloat(c.steer);
        else if (key == "throttle") ok = parseFloat(c.throttle);
        else if (key == "brake") ok = parseFloat(c.brake);
        else if (key == "reverse") {
            ok = value == "0" || value == "1";
            c.reverse = value == "1";
        } else if (key == "zone") {
            auto z = parsePedalZone(value);
            ok = z.has_value();
            if (z) c.zone = *z;
        } else return fail("unknown key '" + key + "'");
        if (!ok) return fail("bad value for '" + key + "': '" + value + "'");
        ++seen;
    }
    if (seen != 6) return fail("expected 6 fields (tick steer throttle brake reverse zone), got " + std::to_string(seen));
    return c;
}

}  // namespace hd
