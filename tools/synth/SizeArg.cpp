#include "tools/synth/SizeArg.h"

#include <charconv>

namespace hd::synth {

std::expected<cv::Size, std::string> parseSize(const std::string& text) {
    const auto bad = [&] { return std::unexpected("size '" + text + "': expected WIDTHxHEIGHT in pixels, e.g. 640x480"); };
    const auto x = text.find('x');
    if (x == std::string::npos) return bad();
    int w = 0, h = 0;
    const char* b = text.data();
    const char* e = text.data() + text.size();
    auto r1 = std::from_chars(b, b + x, w);
    auto r2 = std::from_chars(b + x + 1, e, h);
    if (r1.ec != std::errc{} || r1.ptr != b + x || r2.ec != std::errc{} || r2.ptr != e || w <= 0 || h <= 0) return bad();
    return cv::Size(w, h);
}

}  // namespace hd::synth
