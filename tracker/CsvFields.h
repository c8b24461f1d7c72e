#pragma once
// splitCommas: the fields of one line of HandDrive's comma-separated formats (MotionCsv, the motion
// recording of game/app, the real test set's manifest). Header-only, so that readers which do not
// link the tracker (the motion-recording fuzz target) share it too.

#include <string_view>
#include <vector>

namespace hd {

/// The fields of `line`, without quoting (none of these formats quotes): "a,,b" gives "a", "", "b";
/// an empty line gives one empty field. The views point into `line`.
inline std::vector<std::string_view> splitCommas(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return fields;
}

}  // namespace hd
