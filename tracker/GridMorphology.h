#pragma once
// GridMorphology: binary erosion, dilation, opening and gradient on the tracker's small sampling
// grids (8UC1 masks of 0 and 255, at most a few thousand cells).
//
// The results are those of cv::erode, cv::dilate and cv::morphologyEx with OpenCV's default
// border (cells outside the grid never change the result); the unit tests compare them cell by
// cell. Why not call OpenCV: on a 40x40 grid its per-call set-up (filter engine, border
// handling, dispatch) costs 3-8 us, measured, while the operation itself is well under 1 us, and
// a frame needs about twenty of them. A grid of at most 64 x 64 cells is done on bit rows (one
// 64-bit word a row: a few shifts, ANDs and ORs); a larger one by separable min/max passes over
// byte rows. Both count any non-zero cell as set and write 0 or 255.

#include <opencv2/core/mat.hpp>

namespace hd {

/// Erosion by a kw x kh rectangle centred on the cell (kw, kh odd, >= 1). src: 8UC1, non-empty.
void erodeRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh);
/// Dilation by a kw x kh rectangle centred on the cell (kw, kh odd, >= 1).
void dilateRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh);
/// Opening (erosion, then dilation) by a k x k square: removes specks narrower than k cells.
void openSquare(const cv::Mat& src, cv::Mat& dst, int k);
/// Opening by OpenCV's 5x5 ellipse (a 5x3 block plus the middle column's two ends), the union
/// of a 5x3 rectangle and a 1x5 column.
void openEllipse5(const cv::Mat& src, cv::Mat& dst);
/// Morphological gradient by a 3x3 square (dilation minus erosion): the region's contour cells,
/// one on each side of the boundary.
void gradient3(const cv::Mat& src, cv::Mat& dst);

}  // namespace hd
