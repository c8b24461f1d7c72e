#include "tracker/GridResample.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace hd {

void resizeNearest(const cv::Mat& src, cv::Mat& dst, cv::Size size) {
    CV_Assert(!src.empty() && src.depth() == CV_8U && size.width > 0 && size.height > 0);
    const auto pixel = static_cast<std::size_t>(src.elemSize());
    // The scale factors are computed as cv::resize computes them, so that the floors agree.
    const double ifx = 1.0 / (static_cast<double>(size.width) / src.cols);
    const double ify = 1.0 / (static_cast<double>(size.height) / src.rows);
    thread_local std::vector<std::size_t> xOffset;
    xOffset.resize(static_cast<std::size_t>(size.width));
    for (int x = 0; x < size.width; ++x)
        xOffset[static_cast<std::size_t>(x)] =
            static_cast<std::size_t>(std::min(static_cast<int>(std::floor(x * ifx)), src.cols - 1)) * pixel;
    dst.create(size, src.type());
    // A copy of a size known here is a move or two; one of a run-time size is a call to memcpy
    // per cell, which cost more than the rest of the sampling.
    auto rows = [&]<std::size_t kPixel>() {
        for (int y = 0; y < size.height; ++y) {
            const int sy = std::min(static_cast<int>(std::floor(y * ify)), src.rows - 1);
            const std::uint8_t* in = src.ptr<std::uint8_t>(sy);
            std::uint8_t* out = dst.ptr<std::uint8_t>(y);
            for (int x = 0; x < size.width; ++x)
                std::memcpy(out + static_cast<std::size_t>(x) * kPixel, in + xOffset[static_cast<std::size_t>(x)], kPixel);
        }
    };
    switch (pixel) {
        case 1: rows.operator()<1>(); break;
        case 2: rows.operator()<2>(); break;
        case 3: rows.operator()<3>(); break;
        default: rows.operator()<4>(); break;
    }
}

}  // namespace hd
