#pragma once
// ImageView: a borrowed 8-bit, 3-channel picture (a camera frame with the tracker's overlay drawn on
// it), as plain bytes so that the renderer shows it without knowing OpenCV. Not owned: the bytes
// must stay valid until the render call that reads them returns.

#include <cstdint>

namespace hd {

/// Channel order of one pixel.
enum class PixelOrder : std::uint8_t {
    Bgr,  ///< blue, green, red: OpenCV's order (cv::Mat CV_8UC3)
    Rgb,
};

struct ImageView {
    int width = 0;                         ///< pixels
    int height = 0;                        ///< pixels
    const std::uint8_t* pixels = nullptr;  ///< width * height * 3 bytes, rows top to bottom, tightly packed
    PixelOrder order = PixelOrder::Bgr;
    /// Identifies the picture (e.g. the camera frame index): the texture is uploaded again only when
    /// it or the size changes. -1 = a new picture every time it is handed over.
    std::int64_t serial = -1;

    /// Usable: positive size (at most 8192 per side) and bytes present.
    bool valid() const { return pixels && width > 0 && height > 0 && width <= 8192 && height <= 8192; }
};

}  // namespace hd
