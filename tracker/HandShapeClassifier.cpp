#include "tracker/HandShapeClassifier.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "tracker/GridMorphology.h"
#include "tracker/PointMath.h"

namespace hd {

ShapeHistogram radialHistogram(const std::vector<cv::Point2f>& contour, cv::Point2f centre, float scale) {
    ShapeHistogram h{};
    if (contour.empty() || !(scale > 0.0f)) return h;
    const float binWidth = kShapeMaxRadius / kShapeBins;
    for (const cv::Point2f& p : contour) {
        const float r = length(p.x - centre.x, p.y - centre.y) / scale;
        const int b = std::clamp(static_cast<int>(r / binWidth), 0, kShapeBins - 1);
        h[static_cast<std::size_t>(b)] += 1.0f;
    }
    const float n = static_cast<float>(contour.size());
    for (float& v : h) v /= n;
    return h;
}

ShapeHistogram maskShapeHistogram(const cv::Mat& mask) {
    if (mask.empty() || mask.type() != CV_8UC1) return {};
    // The area and centroid (the zeroth and first moments; integers, so exactly cv::moments's
    // binary ones) and the contour pixels: set pixels with at least one unset 4-neighbour (or on
    // the border), in one pass.
    double m00 = 0, m10 = 0, m01 = 0;
    thread_local std::vector<cv::Point2f> contour;
    contour.clear();
    for (int y = 0; y < mask.rows; ++y) {
        const std::uint8_t* row = mask.ptr<std::uint8_t>(y);
        const std::uint8_t* up = y > 0 ? mask.ptr<std::uint8_t>(y - 1) : nullptr;
        const std::uint8_t* down = y + 1 < mask.rows ? mask.ptr<std::uint8_t>(y + 1) : nullptr;
        for (int x = 0; x < mask.cols; ++x) {
            if (!row[x]) continue;
            m00 += 1;
            m10 += x;
            m01 += y;
            const bool edge = x == 0 || x + 1 == mask.cols || !up || !down || !row[x - 1] || !row[x + 1] ||
                              !up[x] || !down[x];
            if (edge) contour.emplace_back(static_cast<float>(x), static_cast<float>(y));
        }
    }
    if (m00 <= 0.0) return {};
    const cv::Point2f c(static_cast<float>(m10 / m00), static_cast<float>(m01 / m00));
    const float scale = static_cast<float>(std::sqrt(m00 / CV_PI));
    return radialHistogram(contour, c, scale);
}

float histogramDistance(const ShapeHistogram& a, const ShapeHistogram& b) {
    float sa = 0, sb = 0, bc = 0;
    for (int i = 0; i < kShapeBins; ++i) {
        sa += a[static_cast<std::size_t>(i)];
        sb += b[static_cast<std::size_t>(i)];
        bc += std::sqrt(std::max(0.0f, a[static_cast<std::size_t>(i)]) * std::max(0.0f, b[static_cast<std::size_t>(i)]));
    }
    if (!(sa > 0.0f) || !(sb > 0.0f)) return 1.0f;
    bc /= std::sqrt(sa * sb);
    return std::sqrt(std::max(0.0f, 1.0f - std::min(bc, 1.0f)));
}

namespace {

// The templates are drawn at the resolution the tracker sees a hand at: a palm of radius ~8 cells
// on the sampling grid.
constexpr int kTemplateSize = 48;
constexpr float kTemplatePalm = 8.0f;

cv::Mat drawOpenHand() {
    cv::Mat m = cv::Mat::zeros(kTemplateSize, kTemplateSize, CV_8UC1);
    const cv::Point2f c(24.0f, 26.0f);
    cv::circle(m, c, static_cast<int>(kTemplatePalm), 255, cv::FILLED, cv::LINE_8);
    // Five fingers fanned over ~150 degrees, the thumb shorter and off to the side.
    const float angles[5] = {-165.0f, -125.0f, -95.0f, -65.0f, -35.0f};
    const float lengths[5] = {1.25f, 2.0f, 2.2f, 2.05f, 1.7f};
    for (int i = 0; i < 5; ++i) {
        const float a = angles[i] * static_cast<float>(CV_PI) / 180.0f;
        const cv::Point2f tip = c + cv::Point2f(std::cos(a), std::sin(a)) * (kTemplatePalm * lengths[i]);
        cv::line(m, c, tip, 255, 3, cv::LINE_8);
    }
    return m;
}

cv::Mat drawFist() {
    cv::Mat m = cv::Mat::zeros(kTemplateSize, kTemplateSize, CV_8UC1);
    cv::ellipse(m, cv::Point(24, 24), cv::Size(9, 8), 0.0, 0.0, 360.0, 255, cv::FILLED, cv::LINE_8);
    return m;
}

}  // namespace

ShapeHistogram defaultOpenTemplate() { return maskShapeHistogram(drawOpenHand()); }
ShapeHistogram defaultFistTemplate() { return maskShapeHistogram(drawFist()); }

HandShape ShapeHysteresis::update(HandShape vote) {
    changed_ = false;
    if (vote == HandShape::Unknown) return shape_;
    if (vote == shape_) {
        count_ = 0;
        pending_ = HandShape::Unknown;
        return shape_;
    }
    if (shape_ == HandShape::Unknown) {  // the first decided vote is taken at once
        shape_ = vote;
        changed_ = true;
        return shape_;
    }
    if (vote != pending_) {
        pending_ = vote;
        count_ = 0;
    }
    if (++count_ >= framesToFlip_) {
        shape_ = vote;
        pending_ = HandShape::Unknown;
        count_ = 0;
        changed_ = true;
    }
    return shape_;
}

HandShapeClassifier::HandShapeClassifier(int framesToFlip, float margin)
    : open_(defaultOpenTemplate()), fist_(defaultFistTemplate()), margin_(margin), hysteresis_(framesToFlip) {}

HandShape HandShapeClassifier::vote(const ShapeHistogram& h) const {
    float sum = 0.0f;
    for (float v : h) sum += v;
    if (!(sum > 0.0f)) return HandShape::Unknown;
    const float dOpen = histogramDistance(h, open_);
    const float dFist = histogramDistance(h, fist_);
    if (std::abs(dOpen - dFist) < margin_) return HandShape::Unknown;
    return dOpen < dFist ? HandShape::Open : HandShape::Fist;
}

HandShape HandShapeClassifier::vote(const ShapeHistogram& h, float reach) const {
    if (reach > 0.0f && std::isfinite(reach)) {
        if (reach >= kOpenReach) return HandShape::Open;
        if (reach <= kFistReach) return HandShape::Fist;
    }
    return vote(h);
}

namespace {

// The solid cells (8UC1 `solid`) further than `minR` from `centre`: the sum of their unit directions
// from it, and their count. With `side` non-zero, only those on its side.
struct SolidCells {
    cv::Point2f directions{0, 0};
    int count = 0;
};

SolidCells solidCellsBeyond(const cv::Mat& solid, cv::Point2f centre, float minR, cv::Point2f side) {
    SolidCells out;
    for (int j = 0; j < solid.rows; ++j) {
        const std::uint8_t* row = solid.ptr<std::uint8_t>(j);
        for (int i = 0; i < solid.cols; ++i) {
            if (!row[i]) continue;
            const cv::Point2f q(static_cast<float>(i) - centre.x, static_cast<float>(j) - centre.y);
            const float r = length(q.x, q.y);
            if (q.dot(side) < 0.0f || r <= minR) continue;
            out.directions += q / r;
            ++out.count;
        }
    }
    return out;
}

}  // namespace

float fingerReach(const cv::Mat& mask, cv::Point2f palmCentre, float palmRadius, cv::Point2f awayFromForearm,
                  cv::Point2f* side) {
    if (side) *side = cv::Point2f(0, 0);
    if (mask.empty() || mask.type() != CV_8UC1 || !(palmRadius >= 1.0f) || !std::isfinite(palmCentre.x) ||
        !std::isfinite(palmCentre.y))
        return 0.0f;
    const float n = length(awayFromForearm.x, awayFromForearm.y);
    cv::Point2f u = n > 0.0f ? awayFromForearm / n : cv::Point2f(0, 0);
    // Cells that survive an erosion that removes fingers: the palm and, where one is seen, the
    // forearm.
    const int ks = 2 * static_cast<int>(std::lround(0.2f * palmRadius)) + 1;
    cv::Mat solid;
    erodeRect(mask, solid, ks, ks);
    // The forearm as the mask shows it, in any direction: the solid cells further than a finger tip
    // reaches, when they agree on one direction, give the side away from the forearm instead of the
    // chain (whose first ring lies on the wrong side of a forearm pointing at the camera).
    const float limb = kLimbReach * palmRadius;
    const SolidCells seen = solidCellsBeyond(solid, palmCentre, limb, cv::Point2f(0, 0));
    const float seenN = length(seen.directions.x, seen.directions.y);
    if (seen.count >= 3 && seenN > kForearmSeenAgreement * static_cast<float>(seen.count)) u = -seen.directions / seenN;
    if (side) *side = u;
    // A limb as wide as a forearm that leaves the palm on the away side further than a finger tip
    // reaches (the forearm when the chain's direction is wrong, e.g. a hand lowered to the frame's
    // edge): its cells' mean direction.
    const SolidCells far = solidCellsBeyond(solid, palmCentre, limb, u);
    const float farN = length(far.directions.x, far.directions.y);
    const bool hasLimb = far.count >= 3 && farN > 0.0f;
    const cv::Point2f v = hasLimb ? far.directions / farN : cv::Point2f(0, 0);
    std::vector<float> d;
    for (int j = 0; j < mask.rows; ++j) {
        const std::uint8_t* row = mask.ptr<std::uint8_t>(j);
        for (int i = 0; i < mask.cols; ++i) {
            if (!row[i]) continue;
            const cv::Point2f q(static_cast<float>(i) - palmCentre.x, static_cast<float>(j) - palmCentre.y);
            if (q.dot(u) < 0.0f) continue;  // the forearm side
            const float r = length(q.x, q.y);
            if (hasLimb && q.dot(v) > kLimbCos * r) continue;  // the limb's sector
            d.push_back(r);
        }
    }
    if (d.size() < 4) return 0.0f;
    const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(d.size() - 1));
    std::nth_element(d.begin(), d.begin() + k, d.end());
    return d[static_cast<std::size_t>(k)] / palmRadius;
}

float fingerCellShare(const cv::Mat& ownMask, const cv::Mat& palmCore, cv::Point2f palmCentre, cv::Point2f side) {
    if (ownMask.empty() || ownMask.type() != CV_8UC1 || palmCore.size() != ownMask.size() || palmCore.type() != CV_8UC1)
        return 0.0f;
    int own = 0, fingers = 0;
    for (int j = 0; j < ownMask.rows; ++j) {
        const std::uint8_t* o = ownMask.ptr<std::uint8_t>(j);
        const std::uint8_t* c = palmCore.ptr<std::uint8_t>(j);
        for (int i = 0; i < ownMask.cols; ++i) {
            if (!o[i]) continue;
            ++own;
            const cv::Point2f q(static_cast<float>(i) - palmCentre.x, static_cast<float>(j) - palmCentre.y);
            fingers += c[i] == 0 && q.dot(side) >= 0.0f;
        }
    }
    return own > 0 ? static_cast<float>(fingers) / static_cast<float>(own) : 0.0f;
}

float reachWithFingerCells(float reach, float fingerShare) {
    return reach + kFingerShareWeight * (fingerShare - kFistFingerShare);
}

void HandShapeClassifier::setTemplate(HandShape shape, const ShapeHistogram& h) {
    if (shape == HandShape::Open) open_ = h;
    if (shape == HandShape::Fist) fist_ = h;
}

}  // namespace hd
