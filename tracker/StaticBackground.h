#pragma once
// StaticBackground: what in the picture never moves, learnt while tracking. A skin-coloured wall,
// a wooden shelf or a poster is skin to the colour model, but it stays where it is while a
// person's hands never stay still for long. Every few nominal frames a small reduced copy of the
// frame (staticGridCells wide, whatever the frame's size) is compared cell by cell with a running
// mean; a cell whose colour has stayed near its mean for staticStillFrames is static. Hand
// acquisition leaves static cells out, and a hand that sits on static cells for long is suspect
// (it lies on the wall, not on the person).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

namespace hd {

class StaticBackground {
public:
    /// `tuning` must outlive this (the tracker's own copy).
    explicit StaticBackground(const TrackerTuning& tuning) : tuning_(tuning) {}

    /// Forgets everything (a new resolution, a reset).
    void reset();
    /// Feeds one 8UC3 BGR frame, `step` nominal frames after the last one fed to update(); it is
    /// sampled only when tuning.staticUpdateFrames nominal frames have passed since the last
    /// sample (a few tens of microseconds then, nothing otherwise). A frame of another size
    /// starts again.
    void update(const cv::Mat& bgr, int step);

    /// True when the cell under `p` (frame pixels) is static.
    bool isStatic(cv::Point2f p) const;
    /// Share (0..1) of the grid cells whose centres lie within the disk (`centre`, `radius`,
    /// frame pixels) that are static; 0 before anything is learnt or for a disk off the frame.
    float staticShare(cv::Point2f centre, float radius) const;
    /// The disk lies on what never moves: staticShare() at least tuning.staticHandShare (a hand
    /// there may be on the room's skin, not its own).
    bool diskOnStatic(cv::Point2f centre, float radius) const {
        return staticShare(centre, radius) >= tuning_.staticHandShare;
    }
    /// Share (0..1) of the grid cells in the ring between `rInner` and `rOuter` around `centre`
    /// (frame pixels) that are static and whose mean colour is skin to `skin` (probability above
    /// `skinLevel`, 0..255): a wall's patch surrounds whatever lies on it, a person's hand at rest
    /// has its sleeve, its forearm and the room around it.
    float staticSkinShare(cv::Point2f centre, float rInner, float rOuter, const SkinModel& skin, int skinLevel) const;
    /// The static cells as an 8UC1 mask (255 = static) of `size` cells over the whole frame
    /// (nearest cell); all zero before anything is learnt.
    cv::Mat staticMask(cv::Size size) const { return staticMask(size, cv::Rect({0, 0}, size)); }
    /// The same, only the cells `part` of that mask (part.size() cells).
    cv::Mat staticMask(cv::Size size, cv::Rect part) const;

    /// Nominal frames each cell has stayed still, on the grid (for tests).
    const std::vector<int>& stillFrames() const { return still_; }
    cv::Size gridSize() const { return grid_; }

private:
    std::int64_t cellIndex(cv::Point2f p) const;
    bool cellStatic(std::size_t k) const { return still_[k] >= tuning_.staticStillFrames; }
    /// Share (0..1) of the grid cells whose centres lie in the ring rInner..rOuter around `centre`
    /// (frame pixels) for which `counts(k)` holds (k: the cell's index); 0 when the ring holds none.
    template <typename CellPredicate>
    float shareInRing(cv::Point2f centre, float rInner, float rOuter, CellPredicate counts) const;

    const TrackerTuning& tuning_;
    cv::Size frame_;              ///< frame size the grid covers, pixels
    cv::Size grid_;               ///< cells
    std::vector<float> mean_;     ///< running mean per cell, 3 channels (YCrCb)
    std::vector<int> still_;      ///< nominal frames each cell stayed near its mean
    int sinceSample_ = 0;         ///< nominal frames since the last sample
    cv::Mat cells_, ycc_;         ///< reused buffers
};

}  // namespace hd
