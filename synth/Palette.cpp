#include "synth/Palette.h"

#include <utility>

namespace hd::synth {

namespace {

using Named = std::vector<std::pair<std::string, cv::Vec3b>>;

// Skin tones span very light to very dark (BGR); all lie in the usual YCrCb skin chroma band.
const Named& skins() {
    static const Named kSkins = {
        {"light", {180, 200, 238}}, {"medium", {135, 170, 222}}, {"tan", {95, 133, 196}},
        {"brown", {58, 92, 145}},   {"dark", {40, 60, 96}},
    };
    return kSkins;
}

const Named& clothes() {
    static const Named kClothes = {
        {"blue", {150, 82, 34}}, {"grey", {88, 88, 88}},   {"red", {40, 36, 165}},
        {"green", {62, 118, 42}}, {"black", {32, 30, 30}}, {"white", {226, 226, 222}},
    };
    return kClothes;
}

std::vector<std::string> namesOf(const Named& list) {
    std::vector<std::string> out;
    for (const auto& [n, c] : list) out.push_back(n);
    return out;
}

std::expected<cv::Vec3b, std::string> lookup(const Named& list, const std::string& what, const std::string& name) {
    for (const auto& [n, c] : list)
        if (n == name) return c;
    std::string valid;
    for (const auto& [n, c] : list) valid += (valid.empty() ? "" : ", ") + n;
    return std::unexpected(what + " '" + name + "': expected one of " + valid);
}

}  // namespace

std::expected<cv::Vec3b, std::string> skinTone(const std::string& name) { return lookup(skins(), "skin tone", name); }
const std::vector<std::string>& skinToneNames() {
    static const auto kNames = namesOf(skins());
    return kNames;
}
std::expected<cv::Vec3b, std::string> clothingColour(const std::string& name) { return lookup(clothes(), "clothing", name); }
const std::vector<std::string>& clothingNames() {
    static const auto kNames = namesOf(clothes());
    return kNames;
}

}  // namespace hd::synth
