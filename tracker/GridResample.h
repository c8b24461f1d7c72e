#pragma once
// GridResample: the nearest-neighbour resampling of a frame region onto a small sampling grid.
//
// The same cells as cv::resize(..., cv::INTER_NEAREST) (the unit test compares them), without
// its per-call set-up and parallel dispatch, which on a 40x40 grid cost more than the copy: a
// cell reads one source pixel, so the cost is that of the grid, whatever the frame size.

#include <opencv2/core/mat.hpp>

namespace hd {

/// dst (size `size`, src's type) takes, for cell (x, y), src's pixel (floor(x * sw / dw),
/// floor(y * sh / dh)) clamped to src, where (sw, sh) is src's size and (dw, dh) is `size`.
/// src: 8-bit with 1 to 4 channels, non-empty (a region of a larger image is fine).
void resizeNearest(const cv::Mat& src, cv::Mat& dst, cv::Size size);

}  // namespace hd
