#include "tracker/ChainModel.h"

#include <algorithm>
#include <cmath>

#include "tracker/PointMath.h"

namespace hd {

namespace {

cv::Point2f unitOr(cv::Point2f v, cv::Point2f fallback) {
    const float n = length(v.x, v.y);
    if (n > 0.0f && std::isfinite(n)) return v / n;
    const float nf = length(fallback.x, fallback.y);
    if (nf > 0.0f && std::isfinite(nf)) return fallback / nf;
    return {0.0f, 1.0f};
}

}  // namespace

cv::Point2f placeRing(cv::Point2f parent, float parentRadius, cv::Point2f ringMeasured, float ringRadius,
                      cv::Point2f fallbackDir) {
    const float touch = parentRadius + ringRadius;
    const cv::Point2f d = ringMeasured - parent;
    const float dPrime = length(d.x, d.y);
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

// =============================================================================================
// The chain of a tracked hand
// =============================================================================================

bool nearRings(cv::Point2f p, const std::vector<SupportRing>& rings, float reach, float ringScale) {
    return std::any_of(rings.begin(), rings.end(), [&](const SupportRing& ring) {
        return dist(p, {ring.x, ring.y}) < reach + ringScale * ring.radius;
    });
}

void appendForearm(std::vector<Competitor>& c, const HandTrack& hand) {
    const HandTrack& t = hand;
    for (std::size_t k = 0; k < t.rings.size(); ++k) {
        const SupportRing& r = t.rings[k];
        cv::Point2f next;
        if (k + 1 < t.rings.size()) {
            next = {t.rings[k + 1].x, t.rings[k + 1].y};
        } else {
            const cv::Point2f prev = k > 0 ? cv::Point2f{t.rings[k - 1].x, t.rings[k - 1].y} : t.pos;
            next = cv::Point2f{r.x, r.y} + (cv::Point2f{r.x, r.y} - prev);
        }
        c.push_back({{r.x, r.y}, r.radius, next});
    }
}

// Left free (the paper's independent rings), a ring that catches skin of the hand itself wraps
// round the hand and then steals the hand's pixels: hence one rigid forearm direction.
void fitForearm(const cv::Mat& img, HandTrack& hand, const std::vector<Competitor>& others, const SkinModel& skin,
                int skinThreshold, SearchWindow& w, const TrackerTuning& tuning) {
    HandTrack& t = hand;
    if (!t.active || t.rings.empty()) return;
    const std::size_t n = t.rings.size();
    const cv::Point2f mid{t.rings[n / 2].x, t.rings[n / 2].y};
    const cv::Point2f u0 = unit(mid - t.pos);
    const float r2 = t.rings[0].radius;
    const float len = 2.0f * r2 * static_cast<float>(n);
    // One window over the whole forearm (not one per ring): the rings' X2' all come from it.
    const cv::Point2f centre = t.pos + u0 * (t.r + 0.5f * len);
    sampleWindow(w, img, skin, centre, 0.5f * len + tuning.forearmWindowMarginR2 * r2, tuning.forearmGridCells,
                 skinThreshold, Edges::None, tuning);
    cv::Point2f vote(0, 0);
    double mass = 0;
    if (w.valid()) {
        const cv::Point2f nrm(-u0.y, u0.x);
        for (int j = 0; j < w.skin.rows; ++j) {
            const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
            for (int i = 0; i < w.skin.cols; ++i) {
                if (!sk[i]) continue;
                const cv::Point2f q(w.fx(i), w.fy(j));
                const cv::Point2f d = q - t.pos;
                const float along = d.dot(u0), perp = std::abs(d.dot(nrm));
                if (along < t.r || along > t.r + len + r2 || perp > tuning.forearmHalfWidthR2 * r2) continue;
                bool taken = false;
                for (const Competitor& c : others)
                    if (c.dist2(q) < c.r * c.r) {
                        taken = true;
                        break;
                    }
                if (taken) continue;
                vote += unit(d);
                mass += 1.0;
            }
        }
        mass *= static_cast<double>(w.cellX * w.cellY) / (r2 * r2);
    }
    // No forearm seen (a sleeve over it, or out of the picture): the chain keeps its direction.
    cv::Point2f u = mass > tuning.minForearmMassR2 ? unit(vote, u0) : u0;
    t.chainMass = static_cast<float>(mass);
    u = limitTurn(u, u0, tuning.maxForearmTurnDeg);
    // Topology: the forearm leads from the hand to its own elbow, which moves slowly; a chain
    // that points away from it has been captured by the other arm (Fig. 7, 1-b and 2-a).
    const cv::Point2f toElbow = t.elbow - t.pos;
    if (length(toElbow.x, toElbow.y) > t.r) u = limitTurn(u, unit(toElbow), tuning.maxElbowAngleDeg);
    // Eq. 4 down the chain, each ring's X2' taken on the forearm's line.
    std::vector<cv::Point2f> onLine;
    float d = t.r;
    for (std::size_t k = 0; k < n; ++k) {
        d += 2.0f * t.rings[k].radius;
        onLine.push_back(t.pos + u * d);
    }
    relaxChain(t.pos, t.r, t.rings, onLine, u);
}

void updateElbowAnchor(HandTrack& hand, const TrackerTuning& tuning) {
    if (!hand.rings.empty() && hand.chainMass > tuning.elbowMinChainMassR2)
        hand.elbow =
            tuning.elbowKeep * hand.elbow + tuning.elbowGain * cv::Point2f{hand.rings.back().x, hand.rings.back().y};
}

}  // namespace hd
