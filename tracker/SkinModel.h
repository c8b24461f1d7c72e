#pragma once
// SkinModel: the person's skin colour as a 2-D histogram in the CrCb chroma plane (luma is left
// out so that shading and slow lighting changes matter less), learned from the face and adapted
// slowly. It is applied through a 256x256 look-up table: probability = lut[Cr][Cb].

#include <array>
#include <cstdint>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/saturate.hpp>
#include <opencv2/core/types.hpp>

namespace hd {

class SkinModel {
public:
    static constexpr int kBins = 32;  ///< per chroma axis; 8 Cr/Cb levels per bin

    /// A generic prior (a broad box of typical skin chroma) until the person's face is seen.
    SkinModel();

    /// Learns (replaces) the model from the pixels of `rect` in an 8-bit BGR image, sampled on a
    /// grid of at most 64x64. Returns false (model unchanged) for an empty rect/image or one with
    /// too few pixels.
    bool learn(const cv::Mat& bgr, cv::Rect rect);
    /// Blends the histogram of `rect` into the model with weight `rate` (0..1): slow adaptation.
    bool adapt(const cv::Mat& bgr, cv::Rect rect, float rate);
    /// Same from chroma samples already converted (YCrCb patch, 8UC3): used by the tracker on
    /// its face window so that adaptation reads no extra pixels.
    bool adaptFromYCrCb(const cv::Mat& ycrcb, const cv::Mat& mask, float rate);

    /// Background chroma (a YCrCb 8UC3 patch, optional 8UC1 mask): every table entry is weighed
    /// by the ratio skin / (skin + background) of the two normalised histograms, so that chroma
    /// that is also common behind the person (a pale green or beige wall, a wooden shelf) is not
    /// taken for skin. Replaces the previous background; returns false (unchanged) for too few
    /// samples. The background survives learn() and adapt(); resetToPrior() clears it.
    bool setBackground(const cv::Mat& ycrcb, const cv::Mat& mask);
    void clearBackground();
    bool hasBackground() const { return hasBg_; }

    /// Skin probability of one YCrCb pixel, 0..255 (0 for dark pixels and neutral chroma).
    std::uint8_t probability(std::uint8_t y, std::uint8_t cr, std::uint8_t cb) const { return y < 30 ? 0 : lut_[cr][cb]; }
    /// True when the pixel `p` of `bgr` (8UC3, BGR) is skin: probability above `skinThreshold`
    /// (0..255). False for a point outside the image.
    bool isSkin(const cv::Mat& bgr, cv::Point p, int skinThreshold) const;
    /// The same for one BGR colour.
    bool isSkin(cv::Vec3b bgr, int skinThreshold) const {
        const cv::Vec3b c = yCrCbOf(bgr);
        return probability(c[0], c[1], c[2]) > skinThreshold;
    }
    /// One 8-bit BGR pixel in YCrCb, exactly as cv::cvtColor(COLOR_BGR2YCrCb) converts it (its
    /// fixed-point coefficients, 14 fractional bits), without an image per pixel: for the
    /// trackers' sparse samples along a line. Checked against cvtColor for every colour.
    static cv::Vec3b yCrCbOf(cv::Vec3b bgr) {
        constexpr int kShift = 14, kRound = 1 << (kShift - 1), kDelta = 128 << kShift;
        const int b = bgr[0], g = bgr[1], r = bgr[2];
        const int y = (b * 1868 + g * 9617 + r * 4899 + kRound) >> kShift;
        const int cr = ((r - y) * 11682 + kDelta + kRound) >> kShift;
        const int cb = ((b - y) * 9241 + kDelta + kRound) >> kShift;
        return {cv::saturate_cast<std::uint8_t>(y), cv::saturate_cast<std::uint8_t>(cr),
                cv::saturate_cast<std::uint8_t>(cb)};
    }
    /// Probability map (8UC1) of a YCrCb 8UC3 patch.
    void backProject(const cv::Mat& ycrcb, cv::Mat& prob) const;

    /// True once learned from a person (not the generic prior).
    bool learned() const { return learned_; }
    void resetToPrior();

private:
    using Histogram = std::array<float, kBins * kBins>;
    static Histogram histogramOf(const cv::Mat& ycrcb, const cv::Mat& mask);
    void rebuildLut();

    Histogram hist_{};
    Histogram bg_{};  ///< background histogram, normalised to sum 1 (all zero when none)
    bool hasBg_ = false;
    std::array<std::array<std::uint8_t, 256>, 256> lut_{};
    bool learned_ = false;
};

/// Samples `rect` of `bgr` (clipped to the image) onto a grid of at most maxSide x maxSide cells
/// with INTER_LINEAR on the ROI only, so that the cost depends on the grid, not on the frame.
/// Returns an empty Mat for an empty intersection.
cv::Mat sampleRoi(const cv::Mat& bgr, cv::Rect rect, int maxSide);

}  // namespace hd
