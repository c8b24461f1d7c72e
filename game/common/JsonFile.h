#pragma once
// JsonFile: the one guarded way a JSON data file (drive script, track, car settings, controls,
// gesture profile) becomes a JSON value. It never throws, and every way the text can be wrong is
// one line naming the file, where in it (line and column, and the path of the value: `[0].steer`,
// `keyboard.keys.left`) and what was expected:
//
//   drive.json: [0].steer (line 1, column 20): 1e400 does not fit a double (expected a finite number)
//
// Beyond nlohmann's own syntax checks it rejects a key that appears twice in one object (nlohmann
// would silently keep the last) and nesting deeper than kMaxJsonDepth. Loaders then check only their
// fields (common/JsonFields.h). tests/common/GuardedParseTest.cmake fails the build's tests if any
// other source calls nlohmann's parser directly.

#include <cstddef>
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/Printable.h"

namespace hd {

/// Deepest nesting of arrays and objects accepted; HandDrive's formats need 4.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parses a whole JSON text; `source` (usually the file name) starts every error.
std::expected<nlohmann::json, std::string> parseJson(std::string_view text, const std::string& source);

/// `key` in single quotes for an error message, control characters shown as \xNN so that the
/// message stays one line (a JSON key may contain "\n").
std::string quotedKey(std::string_view key);

/// Reads `file` (readTextFile, with `whyNot` as its reason when it cannot be read) and parses it.
std::expected<nlohmann::json, std::string> readJsonFile(const std::filesystem::path& file, std::string_view whyNot);

}  // namespace hd
