#include "common/TextFile.h"

#include <fstream>
#include <sstream>

namespace hd {

std::expected<std::string, std::string> readTextFile(const std::filesystem::path& file, std::string_view whyNot) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::unexpected(file.string() + ": " + std::string(whyNot));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace hd
