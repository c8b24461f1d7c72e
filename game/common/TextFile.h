#pragma once
// TextFile: a whole file read into a string, or one line saying which file could not be read.
// Every loader of the game's data files (tracks, cars, drive scripts, controls, shaders) reads
// through it and then parses the text with its own parser, which the tests also feed directly.

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

namespace hd {

/// The file's bytes; otherwise "<file>: <whyNot>" (whyNot: e.g. "cannot open the track file").
std::expected<std::string, std::string> readTextFile(const std::filesystem::path& file, std::string_view whyNot);

}  // namespace hd
