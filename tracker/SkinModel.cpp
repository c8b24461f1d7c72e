#include "tracker/SkinModel.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hd {

namespace {

// Grey, white and black have no chroma (Cr = Cb = 128): eye whites, teeth, walls, a grey sweater.
// Skin never sits there, however pale, so such pixels are kept out of the model and never match it.
// Chroma within this many levels of (128, 128) is neutral (greys, whites): never skin.
constexpr int kNeutralChroma = 7;

bool nearNeutral(int cr, int cb) {
    const int dr = cr - 128, db = cb - 128;
    return dr * dr + db * db < kNeutralChroma * kNeutralChroma;
}

}  // namespace

cv::Mat sampleRoi(const cv::Mat& bgr, cv::Rect rect, int maxSide) {
    const cv::Rect r = rect & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (r.empty() || maxSide < 1) return {};
    const double s = std::min(1.0, static_cast<double>(maxSide) / std::max(r.width, r.height));
    const cv::Size size(std::max(1, static_cast<int>(std::lround(r.width * s))),
                        std::max(1, static_cast<int>(std::lround(r.height * s))));
    cv::Mat out;
    if (size == r.size()) {
        bgr(r).copyTo(out);
    } else {
        cv::resize(bgr(r), out, size, 0, 0, cv::INTER_LINEAR);
    }
    return out;
}

SkinModel::SkinModel() { resetToPrior(); }

void SkinModel::resetToPrior() {
    // Generic skin chroma (a widely used box: Cr 133..173, Cb 77..127), softened by one bin.
    hist_.fill(0.0f);
    for (int i = 0; i < kBins; ++i)
        for (int j = 0; j < kBins; ++j) {
            const int cr = i * 8 + 4, cb = j * 8 + 4;
            const bool in = cr >= 133 && cr <= 173 && cb >= 77 && cb <= 127;
            const bool near = cr >= 125 && cr <= 181 && cb >= 69 && cb <= 135;
            hist_[static_cast<std::size_t>(i * kBins + j)] = in ? 1.0f : (near ? 0.3f : 0.0f);
        }
    learned_ = false;
    bg_.fill(0.0f);
    hasBg_ = false;
    rebuildLut();
}

bool SkinModel::setBackground(const cv::Mat& ycrcb, const cv::Mat& mask) {
    if (ycrcb.empty() || ycrcb.type() != CV_8UC3) return false;
    if (!mask.empty() && (mask.size() != ycrcb.size() || mask.type() != CV_8UC1)) return false;
    Histogram h = histogramOf(ycrcb, mask);
    float total = 0;
    for (float v : h) total += v;
    if (total < 16.0f) return false;
    for (float& v : h) v /= total;
    bg_ = h;
    hasBg_ = true;
    rebuildLut();
    return true;
}

void SkinModel::clearBackground() {
    bg_.fill(0.0f);
    hasBg_ = false;
    rebuildLut();
}

SkinModel::Histogram SkinModel::histogramOf(const cv::Mat& ycrcb, const cv::Mat& mask) {
    Histogram h{};
    for (int y = 0; y < ycrcb.rows; ++y) {
        const cv::Vec3b* row = ycrcb.ptr<cv::Vec3b>(y);
        const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
        for (int x = 0; x < ycrcb.cols; ++x) {
            if (m && !m[x]) continue;
            // Very dark or saturated-bright pixels carry no reliable chroma (eyes, hair, highlights).
            if (row[x][0] < 30 || row[x][0] > 245) continue;
            if (nearNeutral(row[x][1], row[x][2])) continue;
            h[static_cast<std::size_t>((row[x][1] >> 3) * kBins + (row[x][2] >> 3))] += 1.0f;
        }
    }
    return h;
}

bool SkinModel::learn(const cv::Mat& bgr, cv::Rect rect) {
    if (bgr.empty() || bgr.type() != CV_8UC3) return false;
    cv::Mat patch = sampleRoi(bgr, rect, 64);
    if (patch.empty() || patch.total() < 16) return false;
    cv::Mat ycc;
    cv::cvtColor(patch, ycc, cv::COLOR_BGR2YCrCb);
    Histogram h = histogramOf(ycc, {});
    float total = 0;
    for (float v : h) total += v;
    if (total < 16.0f) return false;
    // Keep the dominant chroma only: the face rectangle also holds eyes, brows, hair and some
    // background; bins below 5% of the peak are dropped as not-skin.
    const float peak = *std::max_element(h.begin(), h.end());
    for (float& v : h) v = v >= 0.05f * peak ? v : 0.0f;
    hist_ = h;
    learned_ = true;
    rebuildLut();
    return true;
}

bool SkinModel::adapt(const cv::Mat& bgr, cv::Rect rect, float rate) {
    if (bgr.empty() || bgr.type() != CV_8UC3) return false;
    cv::Mat patch = sampleRoi(bgr, rect, 32);
    if (patch.empty()) return false;
    cv::Mat ycc;
    cv::cvtColor(patch, ycc, cv::COLOR_BGR2YCrCb);
    cv::Mat prob;
    backProject(ycc, prob);
    return adaptFromYCrCb(ycc, prob > 30, rate);
}

bool SkinModel::adaptFromYCrCb(const cv::Mat& ycrcb, const cv::Mat& mask, float rate) {
    if (ycrcb.empty() || ycrcb.type() != CV_8UC3 || !(rate > 0.0f)) return false;
    Histogram h = histogramOf(ycrcb, mask);
    float total = 0, mine = 0;
    for (float v : h) total += v;
    for (float v : hist_) mine += v;
    if (total < 16.0f || !(mine > 0.0f)) return false;
    rate = std::min(rate, 1.0f);
    // Blend the two histograms at equal total mass so that `rate` means a fraction of the model.
    for (std::size_t i = 0; i < hist_.size(); ++i) hist_[i] = (1.0f - rate) * hist_[i] + rate * h[i] * (mine / total);
    rebuildLut();
    return true;
}

void SkinModel::rebuildLut() {
    // Smooth the histogram by one bin so that hands, lit differently from the face, still match.
    auto smooth = [](const Histogram& in) {
        Histogram s{};
        for (int i = 0; i < kBins; ++i)
            for (int j = 0; j < kBins; ++j) {
                float acc = 0;
                for (int di = -1; di <= 1; ++di)
                    for (int dj = -1; dj <= 1; ++dj) {
                        const int a = i + di, b = j + dj;
                        if (a < 0 || b < 0 || a >= kBins || b >= kBins) continue;
                        const float w = (di == 0 && dj == 0) ? 1.0f : 0.35f;
                        acc += w * in[static_cast<std::size_t>(a * kBins + b)];
                    }
                s[static_cast<std::size_t>(i * kBins + j)] = acc;
            }
        return s;
    };
    const Histogram s = smooth(hist_);
    const float peak = *std::max_element(s.begin(), s.end());
    // Background ratio: skin share / (skin share + background share) per bin, both normalised.
    Histogram ratio;
    ratio.fill(1.0f);
    if (hasBg_) {
        const Histogram b = smooth(bg_);
        float fsum = 0, bsum = 0;
        for (float v : s) fsum += v;
        for (float v : b) bsum += v;
        if (fsum > 0 && bsum > 0)
            for (std::size_t k = 0; k < ratio.size(); ++k) {
                const float f = s[k] / fsum, g = b[k] / bsum;
                ratio[k] = f + g > 0 ? f / (f + g) : 1.0f;
            }
    }
    // One value per bin, then copied to its 8x8 block of the table.
    for (int i = 0; i < kBins; ++i)
        for (int j = 0; j < kBins; ++j) {
            const std::size_t k = static_cast<std::size_t>(i * kBins + j);
            const float v = peak > 0 ? s[k] / peak : 0.0f;
            // Square root: the histogram's tail (less common skin shades) still counts as skin.
            // The background ratio (1 without a background) only removes what the background
            // clearly dominates: full weight from a ratio of 0.6 up (skin chroma that the hands and
            // forearms also put in the background sample), none below 0.25, linear between.
            const float bgWeight = std::clamp((ratio[k] - 0.25f) / 0.35f, 0.0f, 1.0f);
            const float value01 = std::sqrt(std::clamp(v, 0.0f, 1.0f)) * bgWeight;
            const auto value = static_cast<std::uint8_t>(std::lround(255.0f * value01));
            for (int cr = i * 8; cr < i * 8 + 8; ++cr)
                std::fill_n(&lut_[static_cast<std::size_t>(cr)][static_cast<std::size_t>(j * 8)], 8, value);
        }
    // Neutral chroma is never skin: the small disk around (128, 128), cleared after the blocks.
    for (int cr = 128 - kNeutralChroma; cr <= 128 + kNeutralChroma; ++cr)
        for (int cb = 128 - kNeutralChroma; cb <= 128 + kNeutralChroma; ++cb)
            if (nearNeutral(cr, cb)) lut_[static_cast<std::size_t>(cr)][static_cast<std::size_t>(cb)] = 0;
}

bool SkinModel::isSkin(const cv::Mat& bgr, cv::Point p, int skinThreshold) const {
    if (p.x < 0 || p.y < 0 || p.x >= bgr.cols || p.y >= bgr.rows) return false;
    return isSkin(bgr.at<cv::Vec3b>(p.y, p.x), skinThreshold);
}

void SkinModel::backProject(const cv::Mat& ycrcb, cv::Mat& prob) const {
    prob.create(ycrcb.size(), CV_8UC1);
    for (int y = 0; y < ycrcb.rows; ++y) {
        const cv::Vec3b* in = ycrcb.ptr<cv::Vec3b>(y);
        std::uint8_t* out = prob.ptr<std::uint8_t>(y);
        for (int x = 0; x < ycrcb.cols; ++x) {
            // Dark pixels (eyes, shadows, hair) have unstable chroma: never skin.
            out[x] = probability(in[x][0], in[x][1], in[x][2]);
        }
    }
}

}  // namespace hd
