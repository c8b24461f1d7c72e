#include "sim/DriveScript.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/JsonFile.h"
#include "common/TextFile.h"

namespace hd {

namespace {

std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

}  // namespace

std::expected<DriveScript, std::string> DriveScript::load(const std::filesystem::path& file) {
    const auto text = readTextFile(file, "cannot open the drive script (expected a readable JSON file)");
    if (!text) return std::unexpected(text.error());
    return parse(*text, file.string());
}

std::expected<DriveScript, std::string> DriveScript::parse(std::string_view text, std::string_view source) {
    using nlohmann::json;
    const std::string src(source);
    auto parsed = parseJson(text, src);
    if (!parsed) return std::unexpected(parsed.error());
    const json& doc = *parsed;
    if (!doc.is_array())
        return std::unexpected(src + ": expected a JSON array of entries like {\"t\": 0, \"zone\": \"forward\"}");
    if (doc.empty()) return std::unexpected(src + ": expected at least one entry");

    DriveScript script;
    Controls current;
    for (std::size_t i = 0; i < doc.size(); ++i) {
        const json& e = doc[i];
        const std::string where = src + ": entry " + std::to_string(i) + ": ";
        if (!e.is_object()) return std::unexpected(where + "expected an object like {\"t\": 0, \"zone\": \"forward\"}");
        if (!e.contains("t")) return std::unexpected(where + "missing field 't' (seconds)");
        for (auto it = e.begin(); it != e.end(); ++it) {
            const std::string& key = it.key();
            const json& v = it.value();
            auto number = [&](double lo, double hi, const char* unit) -> std::expected<double, std::string> {
                if (!v.is_number())
                    return std::unexpected(where + "field '" + key + "': expected a number " + unit);
                const double x = v.get<double>();
                if (!std::isfinite(x) || x < lo || x > hi)
                    return std::unexpected(where + "field '" + key + "': expected " + fmt(lo) + ".." + fmt(hi) + " " +
                                           unit + ", got " + fmt(x));
                return x;
            };
            if (key == "t") {
                auto x = number(0.0, 1e6, "(seconds)");
                if (!x) return std::unexpected(x.error());
                if (!script.entries_.empty() && *x <= script.entries_.back().timeS)
                    return std::unexpected(where + "field 't': expected a time after the previous entry's " +
                                           fmt(script.entries_.back().timeS) + " s, got " + fmt(*x));
            } else if (key == "steer") {
                auto x = number(-1.0, 1.0, "(-1 = full left .. 1 = full right)");
                if (!x) return std::unexpected(x.error());
                current.steer = static_cast<float>(*x);
            } else if (key == "throttle") {
                auto x = number(0.0, 1.0, "(pedal fraction)");
                if (!x) return std::unexpected(x.error());
                current.throttle = static_cast<float>(*x);
            } else if (key == "brake") {
                auto x = number(0.0, 1.0, "(pedal fraction)");
                if (!x) return std::unexpected(x.error());
                current.brake = static_cast<float>(*x);
            } else if (key == "reverse") {
                if (!v.is_boolean()) return std::unexpected(where + "field 'reverse': expected true or false");
                current.reverse = v.get<bool>();
            } else if (key == "zone") {
                const auto z = v.is_string() ? parsePedalZone(v.get<std::string>()) : std::nullopt;
                if (!z)
                    return std::unexpected(where + "field 'zone': expected one of \"none\", \"forward\", \"neutral\", \"brake\", \"reverse\"");
                current.zone = *z;
            } else {
                return std::unexpected(where + "unknown field " + quotedKey(key) +
                                       " (expected t, zone, steer, throttle, brake, reverse)");
            }
        }
        script.entries_.push_back({e.at("t").get<double>(), current});
    }
    return script;
}

Controls DriveScript::at(double timeS) const {
    // Entries are sorted by time; the active one is the last with t <= timeS. A tiny tolerance keeps
    // "t": 0.1 active from the tick whose time is 0.1 although tick * dt may round just below it.
    constexpr double kEps = 1e-9;
    auto it = std::upper_bound(entries_.begin(), entries_.end(), timeS + kEps,
                               [](double t, const DriveScriptEntry& e) { return t < e.timeS; });
    if (it == entries_.begin()) return Controls{};
    return std::prev(it)->controls;
}

}  // namespace hd
