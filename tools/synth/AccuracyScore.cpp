#include "tools/synth/AccuracyScore.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace hd::synth {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double dist(const PartEstimate& a, const PartEstimate& b) { return std::hypot(double(a.x) - b.x, double(a.y) - b.y); }

double wrapDeg(double d) {
    d = std::fmod(d + 180.0, 360.0);
    if (d < 0) d += 360.0;
    return d - 180.0;
}

}  // namespace

double percentile(std::vector<double> v, double pct) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const double rank = std::ceil(pct / 100.0 * static_cast<double>(v.size()));
    const auto i = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
    return v[i];
}

std::expected<AccuracyReport, std::string> scoreTracking(const std::vector<MotionFrame>& truth,
                                                         const std::vector<MotionFrame>& tracked,
                                                         const ScoreOptions& options, const std::string& name) {
    if (truth.empty()) return std::unexpected(name + ": the ground truth has no frames");
    if (options.width <= 0 || options.height <= 0) return std::unexpected(name + ": frame size must be positive");
    std::map<std::int64_t, const MotionFrame*> byIndex;
    for (const auto& f : tracked) byIndex[f.frameIndex] = &f;
    int matched = 0;
    for (const auto& t : truth) matched += byIndex.count(t.frameIndex) != 0;
    if (matched == 0) return std::unexpected(name + ": no tracked frame has a frame index of the ground truth");

    AccuracyReport r;
    r.name = name;
    r.frames = static_cast<int>(truth.size());
    r.diagonalPx = std::hypot(double(options.width), double(options.height));
    const double tolDiag = options.toleranceDiagFraction * r.diagonalPx;

    MotionFrame lostFrame;
    for (PartId id : kAllParts) lostFrame[id].part = id, lostFrame[id].state = TrackState::Lost;

    std::vector<double> handErr, faceErr, rollErr;
    int shapeRight = 0;
    bool swapped = false;
    double lastAmbiguousS = -kInf;
    // Per part: index into `truth` where the current occlusion ended and recovery is pending.
    std::array<std::int64_t, 3> pending{-1, -1, -1};
    std::array<bool, 3> wasOccluded{false, false, false};

    for (std::size_t i = 0; i < truth.size(); ++i) {
        const MotionFrame& t = truth[i];
        const auto it = byIndex.find(t.frameIndex);
        const MotionFrame& a = it != byIndex.end() ? *it->second : lostFrame;

        for (PartId id : kAllParts) {
            const auto k = static_cast<std::size_t>(id);
            const PartEstimate& tp = t[id];
            const PartEstimate& ap = a[id];
            const bool visible = tp.state == TrackState::Tracking;
            const bool have = ap.state != TrackState::Lost;
            const double err = have ? dist(ap, tp) : kInf;
            if (id != PartId::Face) {
                if (visible && !have) ++r.handFramesLost;
                if (visible && have) handErr.push_back(err);
                if (have && ap.shape != HandShape::Unknown) r.trackerGivesShapes = true;
                if (visible && tp.shape != HandShape::Unknown) {
                    ++r.shapeSamples;
                    shapeRight += have && ap.shape == tp.shape;
                }
            } else if (visible && have) {
                faceErr.push_back(err);
                rollErr.push_back(std::abs(wrapDeg(double(ap.rollDeg) - tp.rollDeg)));
            }

            // Occlusion runs and recovery times.
            const bool occluded = tp.state == TrackState::Occluded;
            if (occluded) {
                if (pending[k] >= 0) {  // occluded again before recovering
                    r.recoveryS.push_back(kInf);
                    pending[k] = -1;
                }
            } else if (wasOccluded[k] && visible) {
                ++r.occlusions;
                pending[k] = static_cast<std::int64_t>(i);
            }
            wasOccluded[k] = occluded;
            if (pending[k] >= 0 && visible && err <= std::max(double(tp.radius), tolDiag)) {
                r.recoveryS.push_back(t.timeS - truth[static_cast<std::size_t>(pending[k])].timeS);
                pending[k] = -1;
            }
        }

        // Identity swaps, only when both hands are in view in the truth and both are tracked.
        const PartEstimate &tR = t[PartId::RightHand], &tL = t[PartId::LeftHand];
        const PartEstimate &aR = a[PartId::RightHand], &aL = a[PartId::LeftHand];
        if (tR.state != TrackState::Lost && tL.state != TrackState::Lost && aR.state != TrackState::Lost &&
            aL.state != TrackState::Lost) {
            const bool ambiguous = dist(tR, tL) < double(tR.radius) + tL.radius || tR.state == TrackState::Occluded ||
                                   tL.state == TrackState::Occluded;
            if (ambiguous) {
                lastAmbiguousS = t.timeS;
            } else {
                const bool now = dist(aR, tL) < dist(aR, tR) || dist(aL, tR) < dist(aL, tL);
                const bool inGrace = t.timeS - lastAmbiguousS <= options.swapGraceS + 1e-9;
                if (now && !swapped && !inGrace) {
                    ++r.identitySwaps;
                    swapped = true;
                } else if (!now) {
                    swapped = false;
                }
            }
            r.swapFrames += swapped;
        }
    }
    for (std::int64_t p : pending)
        if (p >= 0) r.recoveryS.push_back(kInf);

    r.handSamples = static_cast<int>(handErr.size());
    r.medianErrorPx = percentile(handErr, 50);
    r.p95ErrorPx = percentile(handErr, 95);
    r.medianErrorPct = 100.0 * r.medianErrorPx / r.diagonalPx;
    r.p95ErrorPct = 100.0 * r.p95ErrorPx / r.diagonalPx;
    r.shapeAccuracy = r.shapeSamples > 0 ? double(shapeRight) / r.shapeSamples : kNaN;
    r.rollSamples = static_cast<int>(rollErr.size());
    r.rollMedianErrorDeg = percentile(rollErr, 50);
    r.faceMedianErrorPx = percentile(faceErr, 50);
    return r;
}

std::string formatAccuracyTable(const std::vector<AccuracyReport>& reports) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%-34s %6s %8s %6s %8s %6s %5s %6s %5s %13s %7s %6s %7s %7s\n", "run", "frames",
                  "med px", "med %", "p95 px", "p95 %", "swaps", "lost", "occl", "recover s", "shape %", "roll", "face px",
                  "swapped");
    out += line;
    auto num = [](double v, const char* fmt) {
        char b[32];
        if (std::isnan(v)) return std::string("-");
        if (std::isinf(v)) return std::string("never");
        std::snprintf(b, sizeof b, fmt, v);
        return std::string(b);
    };
    for (const auto& r : reports) {
        // Recovery: median / worst over the occlusions that ended.
        std::string rec = "-";
        if (!r.recoveryS.empty())
            rec = num(percentile(r.recoveryS, 50), "%.2f") + "/" + num(*std::max_element(r.recoveryS.begin(), r.recoveryS.end()), "%.2f");
        const std::string shape = r.trackerGivesShapes ? num(100.0 * r.shapeAccuracy, "%.1f") : "n/a";
        std::snprintf(line, sizeof line, "%-34s %6d %8s %6s %8s %6s %5d %6d %5d %13s %7s %6s %7s %7d\n", r.name.c_str(), r.frames,
                      num(r.medianErrorPx, "%.1f").c_str(), num(r.medianErrorPct, "%.2f").c_str(),
                      num(r.p95ErrorPx, "%.1f").c_str(), num(r.p95ErrorPct, "%.2f").c_str(), r.identitySwaps, r.handFramesLost,
                      r.occlusions, rec.c_str(), shape.c_str(), num(r.rollMedianErrorDeg, "%.1f").c_str(),
                      num(r.faceMedianErrorPx, "%.1f").c_str(), r.swapFrames);
        out += line;
    }
    return out;
}

}  // namespace hd::synth
