#pragma once
// Loading CarSettings from JSON, so another car is a data file. Every field is optional (the defaults
// in CarSettings.h apply); keys are the field names in snake_case with the unit suffix, e.g.
//   {"mass_kg": 1400, "torque_curve": [[1000, 180], [4000, 320], [6000, 260], [6500, 0]],
//    "gear_ratios": [3.6, 2.1, 1.4, 1.0, 0.8], "steer_lock_deg": 33}
// See carSettingsKeys() for the full list.

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/CarSettings.h"

namespace hd {

/// Reads a car file; the error names the file, the field and what was expected.
std::expected<CarSettings, std::string> loadCarSettings(const std::filesystem::path& file);
/// Same from JSON text; `source` names it in error messages. Starts from `base`.
std::expected<CarSettings, std::string> parseCarSettings(std::string_view text, std::string_view source,
                                                         const CarSettings& base = {});
/// Every accepted key, in file order.
std::vector<std::string> carSettingsKeys();

}  // namespace hd
