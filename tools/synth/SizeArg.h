#pragma once
// SizeArg: parses "WxH" frame sizes given on command lines.

#include <expected>
#include <string>

#include <opencv2/core/types.hpp>

namespace hd::synth {

/// "640x480" -> {640, 480}. The error names the text and the expected form.
std::expected<cv::Size, std::string> parseSize(const std::string& text);

}  // namespace hd::synth
