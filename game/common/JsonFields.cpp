#include "common/JsonFields.h"

#include <cmath>

#include "common/JsonFile.h"

namespace hd {

std::expected<double, std::string> requiredNumber(const nlohmann::json& o, const char* key, double lo, double hi,
                                                  const std::string& where) {
    if (!o.is_object() || !o.contains(key)) return std::unexpected(where + "." + key + ": missing (expected a number)");
    const nlohmann::json& v = o.at(key);
    if (!v.is_number()) return std::unexpected(where + "." + key + ": expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
        return std::unexpected(where + "." + key + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v.dump());
    return d;
}

std::expected<double, std::string> optionalNumber(const nlohmann::json& o, const char* key, double lo, double hi, double fallback,
                                                  const std::string& where) {
    if (!o.is_object() || !o.contains(key)) return fallback;
    return requiredNumber(o, key, lo, hi, where);
}

std::expected<void, std::string> onlyKnownFields(const nlohmann::json& o, std::initializer_list<const char*> allowed,
                                                 const std::string& where) {
    if (!o.is_object()) return std::unexpected(where + ": expected an object");
    for (auto it = o.begin(); it != o.end(); ++it) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || it.key() == a;
        if (!ok) return std::unexpected(where + ": unknown field " + quotedKey(it.key()));
    }
    return {};
}

}  // namespace hd
