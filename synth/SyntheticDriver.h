#pragma once
// SyntheticDriver: renders a synthetic driver video frame by frame, with exact ground truth.
//
//   hd::synth::SynthConfig config;            // scenario, size, seed, skin, background, noise...
//   hd::synth::SyntheticDriver driver(config);
//   if (!driver.ok()) { report(driver.error()); }
//   cv::Mat frame; hd::MotionFrame truth;
//   while (driver.next(frame, truth)) { ... }
//
// Deterministic: the same config (seed included) gives bit-identical frames and truth, and frame i
// does not depend on which frames were rendered before it (render(i, ...) is random access).
// The camera is not mirrored unless SynthConfig::mirrored: the person's own right hand appears on
// the image's left (on its right when mirrored).

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "synth/Scenario.h"
#include "synth/SynthConfig.h"
#include "tracker/MotionFrame.h"

namespace hd::synth {

/// Values of the per-pixel layer map (lastLayers()): what was drawn frontmost at each pixel.
namespace layer {
inline constexpr std::uint8_t kBackground = 0;
inline constexpr std::uint8_t kSeat = 1;
inline constexpr std::uint8_t kClothing = 2;
inline constexpr std::uint8_t kClothingShade = 3;
inline constexpr std::uint8_t kNeck = 4;  ///< skin
inline constexpr std::uint8_t kHair = 5;
inline constexpr std::uint8_t kEar = 6;   ///< skin
inline constexpr std::uint8_t kFaceFirst = 10;  ///< the face part: kFaceFirst..kFaceLast
inline constexpr std::uint8_t kFace = 10;       ///< skin
inline constexpr std::uint8_t kFaceShade = 11;  ///< darker skin: rim, nose
inline constexpr std::uint8_t kEyeWhite = 12;
inline constexpr std::uint8_t kIris = 13;
inline constexpr std::uint8_t kBrow = 14;
inline constexpr std::uint8_t kLips = 15;
inline constexpr std::uint8_t kFaceLight = 16;  ///< lighter skin: cheeks, nose bridge
inline constexpr std::uint8_t kFaceLast = 16;
/// Per arm: base + 0 sleeve, + 1 forearm skin, + 2 forearm shade, + 3 hand skin, + 4 hand shade,
/// + 5 bare upper-arm skin, + 6 its shade (only with SynthConfig::sleeve other than Long).
inline constexpr std::uint8_t kRightArm = 20;
inline constexpr std::uint8_t kLeftArm = 30;
inline constexpr std::uint8_t kSleeve = 0, kForearm = 1, kForearmShade = 2, kHand = 3, kHandShade = 4, kUpperArm = 5,
                              kUpperArmShade = 6;
/// True for layers drawn in a skin tone (face, neck, ears, forearms, upper arms, hands, and their shades).
bool isSkin(std::uint8_t value);
}  // namespace layer

/// Fraction of a part's own pixels that must be hidden by parts drawn in front of it for the truth
/// to say `occluded` ("mostly hidden").
inline constexpr double kOccludedVisibleFraction = 0.5;
/// A hand's shape can be judged only when all of it is in view: the truth gives its shape as
/// `unknown` while the hand is opening or closing, while more than kShapeHiddenFraction of its
/// pixels in the frame are hidden by parts in front of it, or while the frame's edge cuts off more
/// than kShapeClippedFraction of it (counted on the hand drawn a second time, unclipped: the
/// pedals' lowest zone puts the finger tips below the frame, and a fist then looks like an open
/// hand cut short or the reverse).
inline constexpr double kShapeHiddenFraction = 0.1;
inline constexpr double kShapeClippedFraction = 0.02;

/// Why a hand's truth shape is known or not (SyntheticDriver::lastShapeTruth), for reports that
/// say how many frames the shape score leaves out.
enum class ShapeTruth : std::uint8_t {
    Known,       ///< fully open or closed, in view: scored
    NotInView,   ///< none of the hand is in the frame
    Transition,  ///< opening or closing
    Hidden,      ///< more than kShapeHiddenFraction hidden by the other hand, an arm or the face
    Clipped,     ///< more than kShapeClippedFraction outside the frame
};

class SyntheticDriver {
public:
    explicit SyntheticDriver(const SynthConfig& config);
    /// Renders `scenario` (e.g. Scenario::perform) instead of the one named in the config; the
    /// config's scenario name is ignored.
    SyntheticDriver(const SynthConfig& config, Scenario scenario);
    ~SyntheticDriver();
    /// Movable (a moved-from driver may only be destroyed or assigned to), not copyable.
    SyntheticDriver(SyntheticDriver&&) noexcept;
    SyntheticDriver& operator=(SyntheticDriver&&) noexcept;

    /// False when the config was rejected; error() then says why in one line and next() returns false.
    bool ok() const;
    const std::string& error() const;
    /// Non-fatal notes, e.g. "no photographs in DIR, using the cluttered background"; empty when none.
    const std::string& warning() const;

    const SynthConfig& config() const;
    /// Number of frames next() will produce (the config's, or the scenario's natural length).
    std::int64_t frameCount() const;
    /// Index of the frame the next call to next() renders.
    std::int64_t position() const;
    void rewind();

    /// Renders the next frame (8-bit BGR, config size) and its ground truth; false after the last.
    bool next(cv::Mat& frame, MotionFrame& truth);
    /// Renders frame `index` (0-based; any order). False when out of range or not ok().
    bool render(std::int64_t index, cv::Mat& frame, MotionFrame& truth);
    /// The layer map (CV_8UC1, values from hd::synth::layer) of the last rendered frame (flipped
    /// like the frame when mirrored), before blur and noise (all background before the first frame; with motion blur, the middle sub-frame's).
    const cv::Mat& lastLayers() const;
    /// The pose of the last rendered frame.
    const Pose& lastPose() const;
    /// Why each hand's truth shape (right, left) of the last rendered frame is what it is.
    const std::array<ShapeTruth, 2>& lastShapeTruth() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hd::synth
