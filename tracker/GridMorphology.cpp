#include "tracker/GridMorphology.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hd {
namespace {

// One separable pass of a min (erosion) or max (dilation) filter: along rows with half-width rx,
// then along columns with half-height ry. Only cells inside the grid take part, which is what
// OpenCV's default border value for erode and dilate amounts to. Each offset is one plain loop
// over a row, which the compiler vectorises.
template <bool kMin>
void rectFilter(const cv::Mat& src, cv::Mat& dst, int rx, int ry) {
    CV_Assert(src.type() == CV_8UC1 && rx >= 0 && ry >= 0);
    const int rows = src.rows, cols = src.cols;
    const auto stride = static_cast<std::size_t>(cols);
    auto pick = [](std::uint8_t a, std::uint8_t b) { return kMin ? std::min(a, b) : std::max(a, b); };
    thread_local std::vector<std::uint8_t> tmp;
    tmp.resize(static_cast<std::size_t>(rows) * stride);
    for (int y = 0; y < rows; ++y) {
        const std::uint8_t* in = src.ptr<std::uint8_t>(y);
        std::uint8_t* out = &tmp[static_cast<std::size_t>(y) * stride];
        std::copy(in, in + cols, out);
        for (int d = 1; d <= rx && d < cols; ++d) {
            for (int x = 0; x + d < cols; ++x) out[x] = pick(out[x], in[x + d]);
            for (int x = d; x < cols; ++x) out[x] = pick(out[x], in[x - d]);
        }
    }
    dst.create(rows, cols, CV_8UC1);  // after reading src: dst may be src
    for (int y = 0; y < rows; ++y) {
        std::uint8_t* out = dst.ptr<std::uint8_t>(y);
        const std::uint8_t* mid = &tmp[static_cast<std::size_t>(y) * stride];
        std::copy(mid, mid + cols, out);
        for (int j = std::max(0, y - ry); j <= std::min(rows - 1, y + ry); ++j) {
            if (j == y) continue;
            const std::uint8_t* in = &tmp[static_cast<std::size_t>(j) * stride];
            for (int x = 0; x < cols; ++x) out[x] = pick(out[x], in[x]);
        }
    }
}

// dst = op(a, b) cell by cell (a, b: 8UC1 of one size).
template <typename Op>
void combine(const cv::Mat& a, const cv::Mat& b, cv::Mat& dst, Op op) {
    dst.create(a.rows, a.cols, CV_8UC1);
    for (int y = 0; y < a.rows; ++y) {
        const std::uint8_t* pa = a.ptr<std::uint8_t>(y);
        const std::uint8_t* pb = b.ptr<std::uint8_t>(y);
        std::uint8_t* out = dst.ptr<std::uint8_t>(y);
        for (int x = 0; x < a.cols; ++x) out[x] = op(pa[x], pb[x]);
    }
}

std::uint8_t lower(std::uint8_t a, std::uint8_t b) { return std::min(a, b); }
std::uint8_t upper(std::uint8_t a, std::uint8_t b) { return std::max(a, b); }
std::uint8_t difference(std::uint8_t a, std::uint8_t b) { return static_cast<std::uint8_t>(a > b ? a - b : 0); }

}  // namespace

void erodeRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh) { rectFilter<true>(src, dst, kw / 2, kh / 2); }

void dilateRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh) { rectFilter<false>(src, dst, kw / 2, kh / 2); }

void openSquare(const cv::Mat& src, cv::Mat& dst, int k) {
    cv::Mat eroded;
    erodeRect(src, eroded, k, k);
    dilateRect(eroded, dst, k, k);
}

void openEllipse5(const cv::Mat& src, cv::Mat& dst) {
    // Erosion by a union of kernels is the intersection of the erosions; dilation by it, the
    // union of the dilations.
    cv::Mat a, b, eroded;
    erodeRect(src, a, 5, 3);
    erodeRect(src, b, 1, 5);
    combine(a, b, eroded, lower);
    dilateRect(eroded, a, 5, 3);
    dilateRect(eroded, b, 1, 5);
    combine(a, b, dst, upper);
}

void gradient3(const cv::Mat& src, cv::Mat& dst) {
    cv::Mat dil, ero;
    dilateRect(src, dil, 3, 3);
    erodeRect(src, ero, 3, 3);
    combine(dil, ero, dst, difference);
}

}  // namespace hd
