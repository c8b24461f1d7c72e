#include "input/InputConfig.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "common/JsonFields.h"
#include "common/JsonFile.h"
#include "common/TextFile.h"

namespace hd {

std::string_view toString(GameAction a) {
    switch (a) {
        case GameAction::None: return "none";
        case GameAction::Reset: return "reset";
        case GameAction::Camera: return "camera";
        case GameAction::Pause: return "pause";
    }
    return "none";
}

std::optional<GameAction> parseGameAction(std::string_view name) {
    for (GameAction a : {GameAction::None, GameAction::Reset, GameAction::Camera, GameAction::Pause})
        if (toString(a) == name) return a;
    return std::nullopt;
}

bool isKnownKeyName(std::string_view n) {
    if (n.size() == 1 && ((n[0] >= 'A' && n[0] <= 'Z') || (n[0] >= '0' && n[0] <= '9'))) return true;
    if (n.size() >= 2 && n.size() <= 3 && n[0] == 'F') {
        const int k = std::atoi(std::string(n.substr(1)).c_str());
        if (k >= 1 && k <= 12 && std::to_string(k) == n.substr(1)) return true;
    }
    static const char* kNames[] = {"LEFT", "RIGHT", "UP", "DOWN", "SPACE", "ESCAPE", "ENTER", "TAB", "BACKSPACE",
                                   "LEFT_SHIFT", "RIGHT_SHIFT", "LEFT_CONTROL", "RIGHT_CONTROL", "LEFT_ALT", "RIGHT_ALT"};
    for (const char* k : kNames)
        if (n == k) return true;
    return false;
}

namespace {

using json = nlohmann::json;

std::expected<float, std::string> number(const json& o, const char* key, float lo, float hi, float fallback, const std::string& where) {
    auto v = optionalNumber(o, key, lo, hi, fallback, where);
    if (!v) return std::unexpected(v.error());
    return static_cast<float>(*v);
}

}  // namespace

std::expected<InputConfig, std::string> parseInputConfig(std::string_view text, std::string_view source) {
    const std::string src(source);
    auto parsed = parseJson(text, src);
    if (!parsed) return std::unexpected(parsed.error());
    json& root = *parsed;
    InputConfig c;
    if (auto r = onlyKnownFields(root, {"keyboard", "gamepad", "hand_buttons", "gestures"}, src); !r) return std::unexpected(r.error());
    if (root.contains("keyboard")) {
        const json& k = root["keyboard"];
        const std::string w = src + ": keyboard";
        if (auto r = onlyKnownFields(k, {"steer_rate", "centre_rate", "high_speed_kmh", "high_speed_rate_scale", "high_speed_lock", "keys"}, w); !r)
            return std::unexpected(r.error());
        KeyboardSettings& s = c.keyboard;
        auto sr = number(k, "steer_rate", 0.1f, 50.0f, s.steerRatePerS, w);
        auto cr = number(k, "centre_rate", 0.1f, 50.0f, s.centreRatePerS, w);
        auto hs = number(k, "high_speed_kmh", 1.0f, 400.0f, s.highSpeedMps * 3.6f, w);
        auto rs = number(k, "high_speed_rate_scale", 0.05f, 1.0f, s.highSpeedRateScale, w);
        auto hl = number(k, "high_speed_lock", 0.05f, 1.0f, s.highSpeedLock, w);
        for (auto* r : {&sr, &cr, &hs, &rs, &hl})
            if (!*r) return std::unexpected(r->error());
        s.steerRatePerS = *sr;
        s.centreRatePerS = *cr;
        s.highSpeedMps = *hs / 3.6f;
        s.highSpeedRateScale = *rs;
        s.highSpeedLock = *hl;
        if (k.contains("keys")) {
            const json& keys = k["keys"];
            const std::string kw = w + ".keys";
            if (auto r = onlyKnownFields(keys, {"left", "right", "throttle", "back", "brake", "reset", "pause", "camera", "fullscreen", "quit"}, kw); !r)
                return std::unexpected(r.error());
            const std::pair<const char*, std::vector<std::string>*> slots[] = {
                {"left", &c.keys.left},   {"right", &c.keys.right},   {"throttle", &c.keys.throttle}, {"back", &c.keys.back},
                {"brake", &c.keys.brake}, {"reset", &c.keys.reset},   {"pause", &c.keys.pause},       {"camera", &c.keys.camera},
                {"fullscreen", &c.keys.fullscreen}, {"quit", &c.keys.quit}};
            for (const auto& [name, slot] : slots) {
                if (!keys.contains(name)) continue;
                const json& list = keys[name];
                if (!list.is_array() || list.empty()) return std::unexpected(kw + "." + name + ": expected a non-empty list of key names");
                slot->clear();
                for (const auto& v : list) {
                    if (!v.is_string() || !isKnownKeyName(v.get<std::string>()))
                        return std::unexpected(kw + "." + name + ": unknown key " + v.dump() + " (expected e.g. \"A\", \"LEFT\", \"SPACE\", \"F11\")");
                    slot->push_back(v.get<std::string>());
                }
            }
        }
    }
    if (root.contains("gamepad")) {
        const json& g = root["gamepad"];
        const std::string w = src + ": gamepad";
        if (auto r = onlyKnownFields(g, {"stick_dead_zone", "trigger_dead_zone", "steer_exponent"}, w); !r) return std::unexpected(r.error());
        auto sd = number(g, "stick_dead_zone", 0.0f, 0.9f, c.gamepad.stickDeadZone, w);
        auto td = number(g, "trigger_dead_zone", 0.0f, 0.9f, c.gamepad.triggerDeadZone, w);
        auto ex = number(g, "steer_exponent", 1.0f, 4.0f, c.gamepad.steerExponent, w);
        for (auto* r : {&sd, &td, &ex})
            if (!*r) return std::unexpected(r->error());
        c.gamepad.stickDeadZone = *sd;
        c.gamepad.triggerDeadZone = *td;
        c.gamepad.steerExponent = *ex;
    }
    if (root.contains("hand_buttons")) {
        const json& h = root["hand_buttons"];
        const std::string w = src + ": hand_buttons";
        if (auto r = onlyKnownFields(h, {"right_fist", "right_open", "left_fist", "left_open"}, w); !r) return std::unexpected(r.error());
        const std::pair<const char*, GameAction*> slots[] = {{"right_fist", &c.handButtons.rightFist},
                                                             {"right_open", &c.handButtons.rightOpen},
                                                             {"left_fist", &c.handButtons.leftFist},
                                                             {"left_open", &c.handButtons.leftOpen}};
        for (const auto& [name, slot] : slots) {
            if (!h.contains(name)) continue;
            const json& v = h[name];
            const auto a = v.is_string() ? parseGameAction(v.get<std::string>()) : std::nullopt;
            if (!a) return std::unexpected(w + "." + name + ": expected \"none\", \"reset\", \"camera\" or \"pause\", got " + v.dump());
            *slot = *a;
        }
    }
    if (root.contains("gestures")) {
        const json& g = root["gestures"];
        const std::string w = src + ": gestures";
        if (auto r = onlyKnownFields(g, {"full_lock_deg", "dead_zone_deg", "zone_hysteresis"}, w); !r) return std::unexpected(r.error());
        auto fl = number(g, "full_lock_deg", 20.0f, 360.0f, c.gestures.fullLockDeg, w);
        auto dz = number(g, "dead_zone_deg", 0.0f, 15.0f, c.gestures.deadZoneDeg, w);
        auto zh = number(g, "zone_hysteresis", 0.0f, 1.0f, c.gestures.zoneHysteresis, w);
        for (auto* r : {&fl, &dz, &zh})
            if (!*r) return std::unexpected(r->error());
        c.gestures.fullLockDeg = *fl;
        c.gestures.deadZoneDeg = *dz;
        c.gestures.zoneHysteresis = *zh;
    }
    return c;
}

std::expected<InputConfig, std::string> loadInputConfig(const std::filesystem::path& file) {
    const auto text = readTextFile(file, "cannot read the controls file");
    if (!text) return std::unexpected(text.error());
    return parseInputConfig(*text, file.string());
}

}  // namespace hd
