#include "tracker/StaticBackground.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "tracker/GridResample.h"

namespace hd {

void StaticBackground::reset() {
    frame_ = {};
    grid_ = {};
    mean_.clear();
    still_.clear();
    sinceSample_ = 0;
}

void StaticBackground::update(const cv::Mat& bgr, int step) {
    if (bgr.empty() || bgr.type() != CV_8UC3) return;
    if (bgr.size() != frame_) {
        reset();
        frame_ = bgr.size();
        const int gw = std::max(4, tuning_.staticGridCells);
        grid_ = cv::Size(gw, std::max(4, static_cast<int>(std::lround(gw * static_cast<double>(bgr.rows) / bgr.cols))));
        sinceSample_ = tuning_.staticUpdateFrames;  // sample this frame
    } else {
        sinceSample_ += std::max(1, step);
    }
    if (sinceSample_ < tuning_.staticUpdateFrames) return;
    const int elapsed = sinceSample_;
    sinceSample_ = 0;
    resizeNearest(bgr, cells_, grid_);  // cv::resize's INTER_NEAREST cells, without its set-up
    cv::cvtColor(cells_, ycc_, cv::COLOR_BGR2YCrCb);
    const bool first = mean_.empty();
    if (first) {
        mean_.assign(static_cast<std::size_t>(3 * grid_.area()), 0.0f);
        still_.assign(static_cast<std::size_t>(grid_.area()), 0);
    }
    const float keep = tuning_.staticMeanKeep;
    for (int y = 0; y < grid_.height; ++y) {
        const cv::Vec3b* row = ycc_.ptr<cv::Vec3b>(y);
        for (int x = 0; x < grid_.width; ++x) {
            const std::size_t k = static_cast<std::size_t>(y * grid_.width + x);
            float* m = &mean_[3 * k];
            if (first) {
                for (int c = 0; c < 3; ++c) m[c] = row[x][c];
                continue;
            }
            // Luma counts half: shading and noise move it more than the chroma of a real change.
            const float d = 0.5f * std::abs(static_cast<float>(row[x][0]) - m[0]) +
                            std::abs(static_cast<float>(row[x][1]) - m[1]) +
                            std::abs(static_cast<float>(row[x][2]) - m[2]);
            if (d <= tuning_.staticMaxChangeLevels) {
                still_[k] = std::min(still_[k] + elapsed, 1 << 24);
                for (int c = 0; c < 3; ++c) m[c] = keep * m[c] + (1.0f - keep) * static_cast<float>(row[x][c]);
            } else {
                // Something moved here: the cell starts again from what it shows now.
                still_[k] = 0;
                for (int c = 0; c < 3; ++c) m[c] = row[x][c];
            }
        }
    }
}

std::int64_t StaticBackground::cellIndex(cv::Point2f p) const {
    if (grid_.area() == 0 || still_.empty() || !(std::isfinite(p.x) && std::isfinite(p.y))) return -1;
    const int x = static_cast<int>(std::floor(p.x * static_cast<float>(grid_.width) / static_cast<float>(frame_.width)));
    const int y = static_cast<int>(std::floor(p.y * static_cast<float>(grid_.height) / static_cast<float>(frame_.height)));
    if (x < 0 || y < 0 || x >= grid_.width || y >= grid_.height) return -1;
    return static_cast<std::int64_t>(y) * grid_.width + x;
}

bool StaticBackground::isStatic(cv::Point2f p) const {
    const std::int64_t k = cellIndex(p);
    return k >= 0 && cellStatic(static_cast<std::size_t>(k));
}

template <typename CellPredicate>
float StaticBackground::shareInRing(cv::Point2f centre, float rInner, float rOuter, CellPredicate counts) const {
    const float cw = static_cast<float>(frame_.width) / static_cast<float>(grid_.width);
    const float ch = static_cast<float>(frame_.height) / static_cast<float>(grid_.height);
    const int x0 = std::max(0, static_cast<int>(std::floor((centre.x - rOuter) / cw)));
    const int x1 = std::min(grid_.width - 1, static_cast<int>(std::floor((centre.x + rOuter) / cw)));
    const int y0 = std::max(0, static_cast<int>(std::floor((centre.y - rOuter) / ch)));
    const int y1 = std::min(grid_.height - 1, static_cast<int>(std::floor((centre.y + rOuter) / ch)));
    int in = 0, hits = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const float dx = (static_cast<float>(x) + 0.5f) * cw - centre.x;
            const float dy = (static_cast<float>(y) + 0.5f) * ch - centre.y;
            const float d2 = dx * dx + dy * dy;
            if (d2 > rOuter * rOuter || d2 < rInner * rInner) continue;
            ++in;
            hits += counts(static_cast<std::size_t>(y * grid_.width + x));
        }
    return in > 0 ? static_cast<float>(hits) / static_cast<float>(in) : 0.0f;
}

float StaticBackground::staticShare(cv::Point2f centre, float radius) const {
    if (still_.empty() || !(radius > 0.0f)) return 0.0f;
    return shareInRing(centre, 0.0f, radius, [&](std::size_t k) { return cellStatic(k); });
}

float StaticBackground::staticSkinShare(cv::Point2f centre, float rInner, float rOuter, const SkinModel& skin,
                                        int skinLevel) const {
    if (still_.empty() || !(rOuter > rInner) || !(rInner >= 0.0f)) return 0.0f;
    const auto q = [](float v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); };
    return shareInRing(centre, rInner, rOuter, [&](std::size_t k) {
        if (!cellStatic(k)) return false;
        const float* m = &mean_[3 * k];
        return skin.probability(q(m[0]), q(m[1]), q(m[2])) > skinLevel;
    });
}

cv::Mat StaticBackground::staticMask(cv::Size size, cv::Rect part) const {
    cv::Mat out = cv::Mat::zeros(part.size(), CV_8UC1);
    if (still_.empty() || size.area() == 0) return out;
    std::vector<int> gx(static_cast<std::size_t>(part.width));  // the grid column of each mask column
    for (int x = 0; x < part.width; ++x)
        gx[static_cast<std::size_t>(x)] = std::min(grid_.width - 1, (x + part.x) * grid_.width / size.width);
    for (int y = 0; y < part.height; ++y) {
        std::uint8_t* row = out.ptr<std::uint8_t>(y);
        const int gy = std::min(grid_.height - 1, (y + part.y) * grid_.height / size.height);
        for (int x = 0; x < part.width; ++x)
            row[x] = cellStatic(static_cast<std::size_t>(gy * grid_.width + gx[static_cast<std::size_t>(x)])) ? 255 : 0;
    }
    return out;
}

}  // namespace hd
