#pragma once
// AccuracyScore: scores a tracker's MotionFrames against the synthetic ground truth.
//
// Frames are matched by frame index. A truth frame with no tracked frame counts as lost.
//  - Position error: hands (both pooled), over frames where the truth hand is visible (state
//    tracking) and the tracker did not say lost.
//  - Identity swap: the tracked right hand is nearer the true left hand than the true right one,
//    or vice versa. Counted as events (onsets). Frames where the true hands overlap (centres
//    closer than the sum of their radii) or either hand is occluded are ambiguous and neither
//    start nor end a swap; a tracker then has `swapGraceS` to sort the identities out after the
//    hands separate (the target: right identities within 0.5 s) before a swap counts.
//  - Recovery: after each occlusion of a part ends in the truth, the time until the tracked part
//    is within tolerance again (max of the part's radius and 2% of the frame diagonal); +inf
//    when it never is before the next occlusion or the end.
//  - Shape accuracy: hands, over visible frames whose truth shape is open or fist (transitions
//    are `unknown` in the truth and excluded); a tracked `unknown` counts as wrong.
//  - Face roll: median absolute error (wrapped to +-180 degrees) over visible face frames.

#include <expected>
#include <string>
#include <vector>

#include "tracker/MotionFrame.h"

namespace hd::synth {

struct ScoreOptions {
    int width = 640;   ///< frame size in pixels, for the diagonal
    int height = 480;
    double toleranceDiagFraction = 0.02;  ///< recovery tolerance: max(part radius, this x diagonal)
    double swapGraceS = 0.5;              ///< seconds after an ambiguous frame in which a swap does not count yet
};

struct AccuracyReport {
    std::string name;                ///< label (scenario, tracker)
    int frames = 0;                  ///< truth frames scored
    double diagonalPx = 0.0;
    int handSamples = 0;             ///< hand-frames in the position statistics
    double medianErrorPx = 0.0;      ///< hands; NaN when there are no samples
    double p95ErrorPx = 0.0;
    double medianErrorPct = 0.0;     ///< of the frame diagonal
    double p95ErrorPct = 0.0;
    int identitySwaps = 0;           ///< swap events
    int swapFrames = 0;              ///< frames spent swapped
    int handFramesLost = 0;          ///< hand-frames the tracker said lost (or gave no frame) while the truth hand was in view
    int occlusions = 0;              ///< occlusion runs that ended (all parts)
    std::vector<double> recoveryS;   ///< one per ended occlusion, seconds (+inf = never)
    int shapeSamples = 0;
    double shapeAccuracy = 0.0;      ///< 0..1; NaN when no samples
    bool trackerGivesShapes = false; ///< false when every tracked shape was unknown
    int rollSamples = 0;
    double rollMedianErrorDeg = 0.0; ///< NaN when no samples
    double faceMedianErrorPx = 0.0;  ///< NaN when no samples
};

/// Scores `tracked` against `truth`. Fails (one line) when the truth is empty or no frame indices match.
std::expected<AccuracyReport, std::string> scoreTracking(const std::vector<MotionFrame>& truth,
                                                         const std::vector<MotionFrame>& tracked,
                                                         const ScoreOptions& options, const std::string& name);

/// A fixed-width text table, one row per report, with a header line.
std::string formatAccuracyTable(const std::vector<AccuracyReport>& reports);

/// Nearest-rank percentile (0..100) of unsorted values; NaN when empty.
double percentile(std::vector<double> values, double pct);

}  // namespace hd::synth
