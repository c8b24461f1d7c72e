#include "tracker/GridMorphology.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

namespace hd {
namespace {

// --- Bit rows: grids of at most 64 x 64 cells --------------------------------------------------
//
// The tracker's masks are binary and its grids at most 40 cells wide, so a row fits one 64-bit
// word (bit x = column x) and a whole erosion or dilation is a few shifts, ANDs and ORs a row.
// On a 40x40 grid that is about ten times cheaper than the byte passes below, which remain for
// wider grids. A chain of operations (an opening, the gradient) packs its input once and unpacks
// its result once.

constexpr int kMaxBitCells = 64;
static_assert(std::endian::native == std::endian::little, "bit rows unpack 8 cells as one little-endian word");

struct BitRows {
    int rows = 0, cols = 0;
    std::uint64_t inside = 0;  ///< the bits of the grid's columns
    std::array<std::uint64_t, kMaxBitCells> row{};
};

bool fitsBitRows(const cv::Mat& m) { return m.rows <= kMaxBitCells && m.cols <= kMaxBitCells; }

// Eight cells (bytes) at once: every non-zero byte becomes its low bit, and the multiply gathers
// the eight low bits (bit 8k) into the top byte in order (no two partial products overlap, so
// nothing carries).
std::uint64_t packEight(std::uint64_t bytes) {
    bytes |= bytes >> 4;
    bytes |= bytes >> 2;
    bytes |= bytes >> 1;
    return ((bytes & 0x0101010101010101ULL) * 0x0102040810204080ULL) >> 56;
}

BitRows pack(const cv::Mat& src) {
    CV_Assert(src.type() == CV_8UC1 && fitsBitRows(src));
    BitRows b;
    b.rows = src.rows;
    b.cols = src.cols;
    b.inside = b.cols == 64 ? ~0ULL : (1ULL << b.cols) - 1;
    for (int y = 0; y < b.rows; ++y) {
        const std::uint8_t* in = src.ptr<std::uint8_t>(y);
        std::uint64_t w = 0;
        int x = 0;
        for (; x + 8 <= b.cols; x += 8) {
            std::uint64_t bytes;
            std::memcpy(&bytes, in + x, 8);
            w |= packEight(bytes) << x;
        }
        for (; x < b.cols; ++x) w |= static_cast<std::uint64_t>(in[x] != 0) << x;
        b.row[static_cast<std::size_t>(y)] = w;
    }
    return b;
}

// byte k of kSpread[v] is 255 where bit k of v is set.
constexpr std::array<std::uint64_t, 256> kSpread = [] {
    std::array<std::uint64_t, 256> t{};
    for (std::size_t v = 0; v < 256; ++v)
        for (int k = 0; k < 8; ++k)
            if (v & (1u << k)) t[v] |= 0xFFULL << (8 * k);
    return t;
}();

void unpack(const BitRows& b, cv::Mat& dst) {
    dst.create(b.rows, b.cols, CV_8UC1);
    for (int y = 0; y < b.rows; ++y) {
        std::uint8_t* out = dst.ptr<std::uint8_t>(y);
        const std::uint64_t w = b.row[static_cast<std::size_t>(y)];
        int x = 0;
        for (; x + 8 <= b.cols; x += 8) std::memcpy(out + x, &kSpread[(w >> x) & 0xFF], 8);
        for (; x < b.cols; ++x) out[x] = ((w >> x) & 1) ? 255 : 0;
    }
}

// Erosion (kMin) or dilation by a (2 rx + 1) x (2 ry + 1) rectangle. Cells outside the grid
// take no part: for the erosion they count as set, for the dilation as clear.
template <bool kMin>
BitRows rectFilterBits(const BitRows& in, int rx, int ry) {
    BitRows h = in, out = in;
    const int reachX = std::min(rx, in.cols - 1);  // < 64, so every shift below is defined
    for (int y = 0; y < in.rows; ++y) {
        const std::uint64_t w = in.row[static_cast<std::size_t>(y)];
        std::uint64_t o = w;
        if constexpr (kMin) {
            const std::uint64_t ws = w | ~in.inside;
            o = ws;
            for (int d = 1; d <= reachX; ++d) {
                o &= (ws >> d) | ~(~0ULL >> d);     // column x + d (beyond the word: outside)
                o &= (ws << d) | ((1ULL << d) - 1);  // column x - d (below column 0: outside)
            }
        } else {
            for (int d = 1; d <= reachX; ++d) o |= (w >> d) | (w << d);
        }
        h.row[static_cast<std::size_t>(y)] = o & in.inside;
    }
    for (int y = 0; y < in.rows; ++y) {
        std::uint64_t o = h.row[static_cast<std::size_t>(y)];
        for (int j = std::max(0, y - ry); j <= std::min(in.rows - 1, y + ry); ++j)
            o = kMin ? (o & h.row[static_cast<std::size_t>(j)]) : (o | h.row[static_cast<std::size_t>(j)]);
        out.row[static_cast<std::size_t>(y)] = o;
    }
    return out;
}

template <typename Op>
BitRows combineBits(const BitRows& a, const BitRows& b, Op op) {
    BitRows out = a;
    for (int y = 0; y < a.rows; ++y)
        out.row[static_cast<std::size_t>(y)] =
            op(a.row[static_cast<std::size_t>(y)], b.row[static_cast<std::size_t>(y)]) & a.inside;
    return out;
}

// --- Byte rows: any grid ------------------------------------------------------------------------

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

void erodeRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh) {
    if (fitsBitRows(src)) return unpack(rectFilterBits<true>(pack(src), kw / 2, kh / 2), dst);
    rectFilter<true>(src, dst, kw / 2, kh / 2);
}

void dilateRect(const cv::Mat& src, cv::Mat& dst, int kw, int kh) {
    if (fitsBitRows(src)) return unpack(rectFilterBits<false>(pack(src), kw / 2, kh / 2), dst);
    rectFilter<false>(src, dst, kw / 2, kh / 2);
}

void openSquare(const cv::Mat& src, cv::Mat& dst, int k) {
    if (fitsBitRows(src)) return unpack(rectFilterBits<false>(rectFilterBits<true>(pack(src), k / 2, k / 2), k / 2, k / 2), dst);
    cv::Mat eroded;
    erodeRect(src, eroded, k, k);
    dilateRect(eroded, dst, k, k);
}

void openEllipse5(const cv::Mat& src, cv::Mat& dst) {
    // Erosion by a union of kernels is the intersection of the erosions; dilation by it, the
    // union of the dilations.
    if (fitsBitRows(src)) {
        const BitRows in = pack(src);
        auto both = [](std::uint64_t p, std::uint64_t q) { return p & q; };
        auto either = [](std::uint64_t p, std::uint64_t q) { return p | q; };
        const BitRows eroded = combineBits(rectFilterBits<true>(in, 2, 1), rectFilterBits<true>(in, 0, 2), both);
        return unpack(combineBits(rectFilterBits<false>(eroded, 2, 1), rectFilterBits<false>(eroded, 0, 2), either), dst);
    }
    cv::Mat a, b, eroded;
    erodeRect(src, a, 5, 3);
    erodeRect(src, b, 1, 5);
    combine(a, b, eroded, lower);
    dilateRect(eroded, a, 5, 3);
    dilateRect(eroded, b, 1, 5);
    combine(a, b, dst, upper);
}

void gradient3(const cv::Mat& src, cv::Mat& dst) {
    if (fitsBitRows(src)) {
        const BitRows in = pack(src);
        auto minus = [](std::uint64_t dil, std::uint64_t ero) { return dil & ~ero; };
        return unpack(combineBits(rectFilterBits<false>(in, 1, 1), rectFilterBits<true>(in, 1, 1), minus), dst);
    }
    cv::Mat dil, ero;
    dilateRect(src, dil, 3, 3);
    erodeRect(src, ero, 3, 3);
    combine(dil, ero, dst, difference);
}

}  // namespace hd
