#pragma once
// JsonFields: the checks every JSON data-file loader makes of its fields, each failing with one
// line that names where (file and entry), the field and what was expected. The text itself is
// parsed by common/JsonFile.h, the one guarded JSON parser.

#include <expected>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hd {

/// `object[key]`: a finite number within [lo, hi]. Missing is an error.
std::expected<double, std::string> requiredNumber(const nlohmann::json& object, const char* key, double lo, double hi,
                                                  const std::string& where);
/// The same, but a missing field gives `fallback`.
std::expected<double, std::string> optionalNumber(const nlohmann::json& object, const char* key, double lo, double hi,
                                                  double fallback, const std::string& where);
/// `object` is an object whose fields are all in `allowed`.
std::expected<void, std::string> onlyKnownFields(const nlohmann::json& object, std::initializer_list<const char*> allowed,
                                                 const std::string& where);

}  // namespace hd
