#include "gesture/GestureProfile.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/JsonFields.h"
#include "common/JsonFile.h"
#include "common/TextFile.h"

namespace hd {

namespace {

using json = nlohmann::json;
constexpr const char* kFormat = "handdrive-gesture-profile";

std::expected<float, std::string> number(const json& o, const char* key, float lo, float hi, const std::string& where) {
    auto v = requiredNumber(o, key, lo, hi, where);
    if (!v) return std::unexpected(v.error());
    return static_cast<float>(*v);
}

std::expected<std::vector<float>, std::string> numbers(const json& o, const char* key, std::size_t n, float lo, float hi,
                                                       const std::string& where) {
    if (!o.contains(key) || !o.at(key).is_array() || o.at(key).size() != n)
        return std::unexpected(where + "." + key + ": expected a list of " + std::to_string(n) + " numbers");
    std::vector<float> out;
    for (std::size_t i = 0; i < n; ++i) {
        json wrap = {{"v", o.at(key)[i]}};
        auto v = number(wrap, "v", lo, hi, where + "." + key + "[" + std::to_string(i) + "]");
        if (!v) return std::unexpected(v.error());
        out.push_back(*v);
    }
    return out;
}

}  // namespace

GestureSettings GestureProfile::applyTo(GestureSettings s) const {
    s.steering.wheel = wheel;
    s.pedals.bordersFaceRadii = zoneBordersFaceRadii;
    s.pedals.forwardFullDepthFaceRadii = forwardFullDepthFaceRadii;
    return s;
}

std::string serializeProfile(const GestureProfile& p) {
    auto r4 = [](float v) { return std::round(static_cast<double>(v) * 1e4) / 1e4; };
    auto deg = [&](float rad) { return r4(rad / kDegToRad); };
    json j;
    j["format"] = kFormat;
    j["version"] = kGestureProfileVersion;
    j["wheel"] = {{"hub", {r4(p.wheel.hub.x), r4(p.wheel.hub.y)}},
                  {"radius", r4(p.wheel.radius)},
                  {"rest_deg", deg(p.wheel.restAngleRad)},
                  {"full_left_deg", deg(p.wheel.fullLeftRad)},
                  {"full_right_deg", deg(p.wheel.fullRightRad)}};
    j["pedals"] = {{"borders", {r4(p.zoneBordersFaceRadii[0]), r4(p.zoneBordersFaceRadii[1]), r4(p.zoneBordersFaceRadii[2])}},
                   {"forward_full_depth", r4(p.forwardFullDepthFaceRadii)}};
    return j.dump(2) + "\n";
}

std::expected<GestureProfile, std::string> parseProfile(std::string_view text, std::string_view source) {
    const std::string src(source);
    auto parsed = parseJson(text, src);
    if (!parsed) return std::unexpected(parsed.error());
    json& root = *parsed;
    if (auto r = onlyKnownFields(root, {"format", "version", "wheel", "pedals"}, src); !r) return std::unexpected(r.error());
    if (!root.contains("format") || root["format"] != kFormat)
        return std::unexpected(src + ": format: expected \"" + kFormat + "\"");
    if (!root.contains("version") || !root["version"].is_number_integer() || root["version"].get<long long>() != kGestureProfileVersion)
        return std::unexpected(src + ": version: expected " + std::to_string(kGestureProfileVersion) + ", got " +
                               (root.contains("version") ? root["version"].dump() : std::string("nothing")));
    GestureProfile p;
    const std::string w = src + ": wheel";
    if (!root.contains("wheel")) return std::unexpected(w + ": missing");
    const json& wh = root["wheel"];
    if (auto r = onlyKnownFields(wh, {"hub", "radius", "rest_deg", "full_left_deg", "full_right_deg"}, w); !r) return std::unexpected(r.error());
    auto hub = numbers(wh, "hub", 2, -20.0f, 20.0f, w);
    auto radius = number(wh, "radius", 0.2f, 10.0f, w);
    auto rest = number(wh, "rest_deg", -180.0f, 180.0f, w);
    auto left = number(wh, "full_left_deg", 10.0f, 540.0f, w);
    auto right = number(wh, "full_right_deg", 10.0f, 540.0f, w);
    if (!hub) return std::unexpected(hub.error());
    for (auto* r : {&radius, &rest, &left, &right})
        if (!*r) return std::unexpected(r->error());
    p.wheel.hub = {(*hub)[0], (*hub)[1]};
    p.wheel.radius = *radius;
    p.wheel.restAngleRad = *rest * kDegToRad;
    p.wheel.fullLeftRad = *left * kDegToRad;
    p.wheel.fullRightRad = *right * kDegToRad;
    const std::string pw = src + ": pedals";
    if (!root.contains("pedals")) return std::unexpected(pw + ": missing");
    const json& pe = root["pedals"];
    if (auto r = onlyKnownFields(pe, {"borders", "forward_full_depth"}, pw); !r) return std::unexpected(r.error());
    auto borders = numbers(pe, "borders", 3, -10.0f, 30.0f, pw);
    auto depth = number(pe, "forward_full_depth", 0.05f, 10.0f, pw);
    if (!borders) return std::unexpected(borders.error());
    if (!depth) return std::unexpected(depth.error());
    for (std::size_t i = 0; i < 3; ++i) p.zoneBordersFaceRadii[i] = (*borders)[i];
    if (!(p.zoneBordersFaceRadii[0] < p.zoneBordersFaceRadii[1] && p.zoneBordersFaceRadii[1] < p.zoneBordersFaceRadii[2]))
        return std::unexpected(pw + ".borders: expected three increasing heights (Forward|Neutral, Neutral|Brake, Brake|Reverse)");
    p.forwardFullDepthFaceRadii = *depth;
    return p;
}

std::filesystem::path defaultProfilePath() {
    if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return std::filesystem::path(x) / "handdrive" / "profile.json";
    if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".config" / "handdrive" / "profile.json";
    return "handdrive-profile.json";
}

std::expected<void, std::string> saveProfile(const GestureProfile& profile, const std::filesystem::path& file) {
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << serializeProfile(profile);
    out.flush();
    if (!out) return std::unexpected(file.string() + ": cannot write the gesture profile");
    return {};
}

ProfileLoad loadProfileOrDefaults(const std::filesystem::path& file) {
    ProfileLoad r;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return r;
    const auto text = readTextFile(file, "cannot read the gesture profile");
    std::expected<GestureProfile, std::string> p = text ? parseProfile(*text, file.string()) : std::unexpected(text.error());
    if (p) {
        r.profile = *p;
        return r;
    }
    // Keep the bad file for the user to look at; never overwrite an earlier one.
    std::filesystem::path aside = file.string() + ".bad";
    for (int i = 1; std::filesystem::exists(aside, ec) && i < 1000; ++i) aside = file.string() + ".bad." + std::to_string(i);
    std::filesystem::rename(file, aside, ec);
    r.message = p.error() + "; using the defaults" + (ec ? std::string(" (could not move it aside)") : "; the file is kept as " + aside.string());
    return r;
}

}  // namespace hd
