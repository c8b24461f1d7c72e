#pragma once
// SynthConfig: plain settings of one synthetic driver video. Defaults give a clean 640x480, 30 fps
// clip of the `steering` scenario; every option that degrades the picture is off by default.

#include <cstdint>
#include <expected>
#include <string>

namespace hd::synth {

enum class Background : std::uint8_t {
    Plain,      ///< an evenly lit wall
    Cluttered,  ///< random shapes and lines (a room), no skin-coloured ones
    Photo,      ///< a real photograph from opencv-doc's samples; falls back to Cluttered when missing
    Skin,       ///< large static skin-coloured patches (wood, beige, orange: the skin tones' hues, varied lightness)
};

/// How far the clothing covers the arms. Long is the original drawing: the sleeve covers the upper
/// arm with a cuff over the elbow (the forearm is bare, as if pushed up). The others show bare skin
/// (skin layers) where the sleeve stops.
enum class Sleeve : std::uint8_t {
    Long,   ///< sleeve over the upper arm, cuff at the elbow (the original drawing)
    Elbow,  ///< sleeve ends just above the elbow, no cuff: the elbow is bare
    Short,  ///< a T-shirt sleeve over the top 40 % of the upper arm
    None,   ///< bare arms from the shoulder (a sleeveless top)
};

struct SynthConfig {
    std::string scenario = "steering";  ///< see Scenario::names()
    int width = 640;                    ///< pixels, 160..1280
    int height = 480;                   ///< pixels, 120..720
    double fps = 30.0;                  ///< frames per second, 1..240
    std::int64_t frames = 0;            ///< number of frames; 0 = the scenario's natural length
    std::uint64_t seed = 1;             ///< everything random (clutter, clothing when "auto", noise, `drive`) follows it
    std::string skin = "medium";        ///< light, medium, tan, brown, dark
    std::string clothing = "auto";      ///< blue, grey, red, green, black, white, skin, or auto (from the seed; never skin)
    Background background = Background::Plain;
    std::string photoDir = "/usr/share/doc/opencv-doc/examples/data";  ///< where Background::Photo looks for *.jpg
    double noiseSigma = 0.0;            ///< Gaussian sensor noise, grey levels (0 = off), 0..50
    bool motionBlur = false;            ///< average sub-frames over the shutter time (3x the render cost)
    int jpegQuality = 0;                ///< 1..100: round-trip each frame through JPEG; 0 = off
    bool lightingChanges = false;       ///< slow changes of brightness and of a side light
    bool varyPerson = false;            ///< a build and seat position drawn from the seed (see variedBody); off = the standard person
    Sleeve sleeve = Sleeve::Long;       ///< how much arm the clothing covers
    /// Distance to the camera: the face's height (its ellipse, at the clip's first frame) as a share
    /// of the frame height, 0.08..0.35; the whole person and the truth are scaled to give it.
    /// 0 = the standard distance (a face of about 0.21 of the frame).
    double faceHeightShare = 0.0;
    /// A selfie camera: the image is flipped left-right, so the person's own right hand appears on
    /// the image's right. The truth is flipped with it (x -> width-1-x, roll sign); parts keep
    /// their names (the person's right hand stays right_hand).
    bool mirrored = false;
    /// Other faces behind the driver, 0..2: static head-and-shoulders figures (a person sitting
    /// still further back, or a poster) beside the driver's head, at 0.45..0.7 of the driver's
    /// face size, in another skin tone. Not in the truth.
    int bystanders = 0;
    /// A camera's automatic exposure: every 2.5 s the whole picture's gain jumps to 0.65..1.4 and
    /// settles back to 1 with a time constant of 0.7 s (the camera hunting after a change).
    bool exposureChanges = false;
    /// Arms stretched towards the camera, 0..1 (BodyLayout::armReach): 0 = the standard pose (the
    /// upper arm hangs); 1 = straight arms pointing at the camera, hands 1.3x larger.
    double armReach = 0.0;
};

/// Checks ranges and names; the error is one line naming the field and what was expected.
std::expected<void, std::string> validate(const SynthConfig& config);

/// "plain" / "cluttered" / "photo" / "skin".
std::expected<Background, std::string> parseBackground(const std::string& name);
const char* toString(Background background);

/// "long" / "elbow" / "short" / "none".
std::expected<Sleeve, std::string> parseSleeve(const std::string& name);
const char* toString(Sleeve sleeve);

}  // namespace hd::synth
