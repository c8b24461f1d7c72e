#include "synth/SynthConfig.h"

#include <array>
#include <cmath>
#include <string_view>

#include "synth/Palette.h"
#include "synth/Scenario.h"

namespace hd::synth {

std::expected<void, std::string> validate(const SynthConfig& c) {
    if (!Scenario::make(c.scenario, c.seed)) return std::unexpected(Scenario::make(c.scenario, c.seed).error());
    if (c.width < 160 || c.width > 1280 || c.height < 120 || c.height > 720)
        return std::unexpected("size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                               ": expected a width of 160..1280 and a height of 120..720 pixels");
    if (c.width % 2 != 0 || c.height % 2 != 0)
        return std::unexpected("size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                               ": expected even width and height (video codecs need them)");
    if (!std::isfinite(c.fps) || c.fps < 1.0 || c.fps > 240.0) return std::unexpected("fps: expected 1..240 frames per second");
    if (c.frames < 0 || c.frames > 1'000'000) return std::unexpected("frames: expected 0 (natural length) .. 1000000");
    if (!skinTone(c.skin)) return std::unexpected(skinTone(c.skin).error());
    if (c.clothing != "auto" && c.clothing != "skin" && !clothingColour(c.clothing))
        return std::unexpected(clothingColour(c.clothing).error() + " or skin");
    if (c.bystanders < 0 || c.bystanders > 2) return std::unexpected("bystanders: expected 0, 1 or 2 other faces");
    if (!std::isfinite(c.noiseSigma) || c.noiseSigma < 0.0 || c.noiseSigma > 50.0)
        return std::unexpected("noise: expected a standard deviation of 0..50 grey levels");
    if (c.jpegQuality < 0 || c.jpegQuality > 100) return std::unexpected("jpeg quality: expected 1..100, or 0 for off");
    if (!std::isfinite(c.armReach) || c.armReach < 0.0 || c.armReach > 1.0)
        return std::unexpected("arm reach: expected 0 (the upper arm hangs) .. 1 (straight arms towards the camera)");
    if (!std::isfinite(c.faceHeightShare) || (c.faceHeightShare != 0.0 && (c.faceHeightShare < 0.08 || c.faceHeightShare > 0.35)))
        return std::unexpected("face height: expected a share of the frame height of 0.08..0.35, or 0 for the standard distance");
    return {};
}

std::expected<Background, std::string> parseBackground(const std::string& name) {
    if (name == "plain") return Background::Plain;
    if (name == "cluttered") return Background::Cluttered;
    if (name == "photo") return Background::Photo;
    if (name == "skin") return Background::Skin;
    return std::unexpected("background '" + name + "': expected plain, cluttered, photo or skin");
}

const char* toString(Background b) {
    switch (b) {
        case Background::Plain: return "plain";
        case Background::Cluttered: return "cluttered";
        case Background::Photo: return "photo";
        case Background::Skin: return "skin";
    }
    return "?";
}

std::expected<Sleeve, std::string> parseSleeve(const std::string& name) {
    if (name == "long") return Sleeve::Long;
    if (name == "elbow") return Sleeve::Elbow;
    if (name == "short") return Sleeve::Short;
    if (name == "none") return Sleeve::None;
    return std::unexpected("sleeve '" + name + "': expected long, elbow, short or none");
}

const char* toString(Sleeve s) {
    switch (s) {
        case Sleeve::Long: return "long";
        case Sleeve::Elbow: return "elbow";
        case Sleeve::Short: return "short";
        case Sleeve::None: return "none";
    }
    return "?";
}

}  // namespace hd::synth
