#pragma once
// HandShapeClassifier: open hand ("paper") vs fist ("stone") from the distribution of the hand's
// contour (edge) pixels, compared with an open and a fist template, with hysteresis.
//
// The descriptor is the radial distribution of contour pixels around the palm centre, normalised
// by the hand's equivalent radius sqrt(area / pi): a fist's contour sits near 1, an open hand's
// spreads out to the finger tips and in to the gaps between the fingers. It is scale invariant
// (z changes nothing) and rotation invariant (steering turns the hands).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/MotionFrame.h"

namespace hd {

inline constexpr int kShapeBins = 10;
/// Normalised histogram (sums to 1 when any contour pixel was seen; all zeros otherwise).
using ShapeHistogram = std::array<float, kShapeBins>;

/// Largest normalised radius the histogram covers; contour pixels further out go in the last bin.
inline constexpr float kShapeMaxRadius = 2.0f;

/// Radial histogram of `contour` points around `centre`, radii divided by `scale` (> 0).
/// No points or scale <= 0 gives all zeros.
ShapeHistogram radialHistogram(const std::vector<cv::Point2f>& contour, cv::Point2f centre, float scale);

/// Histogram of the contour of a binary 8-bit mask (non-zero = hand), around the mask's centroid,
/// scaled by its equivalent radius. An empty mask gives all zeros.
ShapeHistogram maskShapeHistogram(const cv::Mat& mask);

/// Bhattacharyya distance-like measure in [0, 1]: 0 for identical histograms, 1 for disjoint or
/// when either histogram is all zeros.
float histogramDistance(const ShapeHistogram& a, const ShapeHistogram& b);

/// Finger reach (beyond the paper): how far the hand's own cells reach from the palm centre, away
/// from the forearm, in palm radii (the radius of the largest disk inside the palm cells). All
/// in grid cells: cell (i, j) of `mask` (8UC1) sits at (i, j); `awayFromForearm` need not be unit,
/// and a forearm the mask itself shows (kForearmSeenAgreement) overrides it.
/// The 99th percentile of the distances of the mask cells on the far side of the palm centre (the
/// forearm side is left out, so a bare forearm does not look like fingers). A fist reaches about
/// 1.1-1.25 palm radii, an open hand (fingers spread or held together) 1.25-1.6 on the synthetic
/// set at the tracker's 40-cell grid (measured). 0 when undefined. `side`, when given, receives
/// the unit direction the reach was measured towards (zero when undefined).
float fingerReach(const cv::Mat& mask, cv::Point2f palmCentre, float palmRadius, cv::Point2f awayFromForearm,
                  cv::Point2f* side = nullptr);
/// Reach at or above which a hand votes open, at or below which it votes fist; between the two
/// the radial histograms decide.
inline constexpr float kOpenReach = 1.27f;
inline constexpr float kFistReach = 1.24f;

/// Finger cells (beyond the paper): the share of the hand's own cells `ownMask` (8UC1) that are not
/// in `palmCore` (8UC1, same size: the skin opened by the 5x5 ellipse of the search window, which
/// removes fingers and keeps the palm and the forearm) and lie on the fingers' side of the palm
/// centre (cells (i, j) at (i, j); `side` as fingerReach() gives it; zero: every side). The wrist
/// beside a fist is as thin as a finger: on the forearm's side it is no finger. 0 when undefined.
float fingerCellShare(const cv::Mat& ownMask, const cv::Mat& palmCore, cv::Point2f palmCentre, cv::Point2f side);
/// The reach a vote compares with kOpenReach and kFistReach, once the finger cells are counted:
/// reach + kFingerShareWeight * (share - kFistFingerShare). A square fist's corners reach about
/// 1.4 palm radii, as far as short fingers (fists read open on the tuning sets' `drive`), but its
/// cells are nearly all palm core. On the twelve clean tuning sets a fist's own cells are a median
/// 0.6 % finger cells on the fingers' side and an open hand's 6.0 %; the weight and the offset are
/// the best on a grid over those sets' hand-frames (per-frame votes, with the side of addition 28:
/// 93.8 -> 94.1 % right; counted on every side, TRACKER.md addition 26, 4 and 0.036 were best).
inline constexpr float kFingerShareWeight = 6.0f;
inline constexpr float kFistFingerShare = 0.025f;
/// Below this R1 (pixels) a finger is under 3 px wide and the opening removes the resampled
/// edge's steps as much as fingers: the reach votes alone (the tuning set far-s2 at 320x240:
/// shape 81.7 % with the reach alone, 79.3 % with the finger cells at every size, 80.6 % with them
/// from 8 px).
inline constexpr float kFingerCellsMinRadiusPx = 8.0f;
float reachWithFingerCells(float reach, float fingerShare);
/// Cells that survive the erosion further than this (palm radii) are a limb, not fingers. Where they
/// lie on one side they are the forearm (kForearmSeenAgreement); those left on the far side are
/// another limb, and the cells within the cone of cosine kLimbCos around its direction are left out
/// of the reach.
inline constexpr float kLimbReach = 2.2f;
inline constexpr float kLimbCos = 0.5f;
/// The forearm seen in the mask (addition 27 of TRACKER.md): cells that survive the erosion beyond
/// kLimbReach palm radii, in any direction, point at the forearm when their mean unit direction is
/// longer than this (they lie on one side); the reach is then measured on the other side, whatever
/// `awayFromForearm` says.
inline constexpr float kForearmSeenAgreement = 0.5f;

/// Built-in templates drawn procedurally (a palm with five spread fingers; a closed fist), through
/// the same descriptor code, at the given mask size.
ShapeHistogram defaultOpenTemplate();
ShapeHistogram defaultFistTemplate();

/// A press (open -> fist) or release (fist -> open) of one hand.
struct ShapeEvent {
    enum class Kind : std::uint8_t { Press, Release };
    PartId hand = PartId::RightHand;
    Kind kind = Kind::Press;
    std::int64_t frameIndex = 0;
};

/// Hysteresis on a per-frame vote: the reported shape flips only after `framesToFlip` votes in a
/// row for the other shape. Votes of Unknown (no hand, ambiguous) neither confirm nor flip.
class ShapeHysteresis {
public:
    explicit ShapeHysteresis(int framesToFlip = 3) : framesToFlip_(framesToFlip < 1 ? 1 : framesToFlip) {}
    /// Feeds one vote; returns the reported shape after it.
    HandShape update(HandShape vote);
    HandShape shape() const { return shape_; }
    /// True when the last update changed the reported shape.
    bool changed() const { return changed_; }
    void reset() { *this = ShapeHysteresis(framesToFlip_); }

private:
    int framesToFlip_;
    HandShape shape_ = HandShape::Unknown;
    HandShape pending_ = HandShape::Unknown;
    int count_ = 0;
    bool changed_ = false;
};

/// Per-hand classifier: templates (built-in or recalibrated) and a hysteresis.
class HandShapeClassifier {
public:
    HandShapeClassifier(int framesToFlip = 3, float margin = 0.02f);
    /// The vote for one histogram: the nearer template, or Unknown when the two distances differ by
    /// less than the margin or the histogram is empty.
    HandShape vote(const ShapeHistogram& h) const;
    /// With the finger reach (fingerReach(); 0 = not measured): open from kOpenReach up, fist
    /// from kFistReach down, the histogram vote between.
    HandShape vote(const ShapeHistogram& h, float reach) const;
    HandShape update(const ShapeHistogram& h, float reach) { return hysteresis_.update(vote(h, reach)); }
    /// Votes and runs the hysteresis; returns the reported shape.
    HandShape update(const ShapeHistogram& h) { return hysteresis_.update(vote(h)); }
    /// Feeds an Unknown vote (hand not measured this frame).
    HandShape updateUnknown() { return hysteresis_.update(HandShape::Unknown); }
    const ShapeHysteresis& hysteresis() const { return hysteresis_; }
    /// Replaces a template (calibration): Open or Fist; Unknown is ignored.
    void setTemplate(HandShape shape, const ShapeHistogram& h);
    const ShapeHistogram& openTemplate() const { return open_; }
    const ShapeHistogram& fistTemplate() const { return fist_; }
    void resetState() { hysteresis_.reset(); }

private:
    ShapeHistogram open_, fist_;
    float margin_;
    ShapeHysteresis hysteresis_;
};

}  // namespace hd
