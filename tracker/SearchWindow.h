#pragma once
// SearchWindow: a square window of the frame around a part's prediction, resampled to a bounded
// sampling grid, with its skin, edge and core (palm) cells. Every per-frame measurement reads one.
// The work per frame therefore depends on the grid, not on the frame resolution: a 1280x720
// frame costs what a 320x240 one does once the parts are found.

#include <cmath>
#include <cstdint>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/SkinModel.h"
#include "tracker/TrackerTuning.h"

namespace hd {

struct SearchWindow {
    cv::Rect roi;                ///< frame pixels covered
    float cellX = 1, cellY = 1;  ///< frame pixels per cell
    cv::Mat ycc;                 ///< YCrCb cells
    cv::Mat skin;                ///< 8UC1, 255 = skin cell
    cv::Mat edge;                ///< 8UC1, 255 = edge cell (skin contour or luminance edge near skin)
    cv::Mat core;                ///< 8UC1: the skin cells the centroids use (the palm for hands: fingers opened away)
    cv::Mat bgrCells, skinBuf, edgeBuf, coreBuf;  ///< reused buffers
    bool valid() const { return !skin.empty(); }
    /// Frame x, y (pixels) of the centre of cell column i / row j.
    float fx(int i) const { return static_cast<float>(roi.x) + (static_cast<float>(i) + 0.5f) * cellX - 0.5f; }
    float fy(int j) const { return static_cast<float>(roi.y) + (static_cast<float>(j) + 0.5f) * cellY - 0.5f; }
};

/// TrackerSettings::skinThreshold (0..1) as the level (0..255) skin probabilities are compared with.
inline int skinLevel(float threshold) { return static_cast<int>(std::lround(threshold * 255.0f)); }

/// Which edge cells a window gathers (Eq. 2).
enum class Edges : std::uint8_t {
    None,
    Contour,         ///< the skin region's contour only
    ContourAndLuma,  ///< plus strong luminance edges next to skin (a hand lying on other skin)
};

/// Fills `w` from `bgr` (8UC3): the window of half-side `half` (pixels) around `centre`, on a grid
/// of at most `grid` x `grid` cells, skin where the model's probability exceeds `skinThreshold`
/// (0..255). With `palmCore` the core cells are the skin opened by a 5x5 ellipse (fingers
/// removed), else the skin itself. Leaves `w` invalid when the window lies outside the frame.
/// The buffers are reused from call to call: no allocation in steady state.
void sampleWindow(SearchWindow& w, const cv::Mat& bgr, const SkinModel& skin, cv::Point2f centre, float half, int grid,
                  int skinThreshold, Edges edges, const TrackerTuning& tuning, bool palmCore = false);

}  // namespace hd
