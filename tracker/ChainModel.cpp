#include "tracker/ChainModel.h"

#include <cmath>

namespace hd {

namespace {

cv::Point2f unitOr(cv::Point2f v, cv::Point2f fallback) {
    const float n = std::hypot(v.x, v.y);
    if (n > 0.0f && std::isfinite(n)) return v / n;
    const float nf = std::hypot(fallback.x, fallback.y);
    if (nf > 0.0f && std::isfinite(nf)) return fallback / nf;
    return {0.0f, 1.0f};
}

}  // namespace

cv::Point2f placeRing(cv::Point2f parent, float parentRadius, cv::Point2f ringMeasured, float ringRadius,
                      cv::Point2f fallbackDir) {
    const float touch = parentRadius + ringRadius;
    const cv::Point2f d = ringMeasured - parent;
    const float dPrime = std::hypot(d.x, d.y);
    if (!(dPrime > 0.0f) || !std::isfinite(dPrime)) return parent + unitOr({0, 0}, fallbackDir) * touch;
    // Eq. 4 as a weighted mean of X1 and X2': identical to X1 + (R1 + R2) (X2' - X1) / D', the point
    // of the ray X1 -> X2' at touching distance (also when X2' lies inside the parent, D' < R1 + R2).
    return (ringMeasured * touch + parent * (dPrime - touch)) / dPrime;
}

void relaxChain(cv::Point2f hand, float handRadius, std::vector<SupportRing>& rings,
                const std::vector<cv::Point2f>& measured, cv::Point2f fallbackDir) {
    cv::Point2f parent = hand;
    float parentR = handRadius;
    cv::Point2f dir = fallbackDir;
    for (std::size_t k = 0; k < rings.size(); ++k) {
        const cv::Point2f m = k < measured.size() ? measured[k] : cv::Point2f{rings[k].x, rings[k].y};
        const cv::Point2f p = placeRing(parent, parentR, m, rings[k].radius, dir);
        dir = p - parent;  // a ring with no direction of its own continues the chain straight
        rings[k].x = p.x;
        rings[k].y = p.y;
        parent = p;
        parentR = rings[k].radius;
    }
}

std::vector<SupportRing> straightChain(cv::Point2f hand, float handRadius, cv::Point2f towards, int count,
                                       float ringRadius) {
    std::vector<SupportRing> rings;
    const cv::Point2f u = unitOr(towards - hand, {0.0f, 1.0f});
    float dist = handRadius + ringRadius;
    for (int k = 0; k < count; ++k) {
        const cv::Point2f p = hand + u * dist;
        rings.push_back({p.x, p.y, ringRadius});
        dist += 2.0f * ringRadius;
    }
    return rings;
}

}  // namespace hd
