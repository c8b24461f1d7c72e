#pragma once
// Palette: the named colours of the synthetic driver (BGR, 8 bit).

#include <expected>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>

namespace hd::synth {

/// Skin tones by name: light, medium, tan, brown, dark.
std::expected<cv::Vec3b, std::string> skinTone(const std::string& name);
const std::vector<std::string>& skinToneNames();
/// Clothing colours by name: blue, grey, red, green, black, white. None of them is skin-like.
std::expected<cv::Vec3b, std::string> clothingColour(const std::string& name);
const std::vector<std::string>& clothingNames();

}  // namespace hd::synth
