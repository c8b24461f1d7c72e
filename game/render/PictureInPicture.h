#pragma once
// PictureInPicture: the camera picture (with the gesture overlay already drawn on it) shown in the
// top-right corner of the frame, about 28 % of the frame's width, aspect kept, with a thin border.
// One GL texture, uploaded again only when a new picture arrives (ImageView::serial), drawn as one
// quad with its own small shader (shaders/pip.*) so that it needs neither the HUD nor ImGui.

#include <cstdint>
#include <expected>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>

#include "render/ImageView.h"
#include "render/Shader.h"

namespace hd {

struct PictureInPictureSettings {
    float widthShare = 0.28f;                    ///< picture width as a share of the frame width (0.05..1)
    float marginShare = 0.012f;                  ///< gap to the frame's edges, share of the frame width
    glm::vec3 borderColor{0.92f, 0.92f, 0.92f};  ///< display colour (0..1)
};

/// A rectangle in frame pixels, origin at the top-left (as in a screenshot), y down.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool empty() const { return width <= 0 || height <= 0; }
    bool operator==(const PixelRect&) const = default;
};

/// Where an imageWidth x imageHeight picture goes in a frame of `frame` pixels: top-right, below
/// `topReservedPx` (the HUD's top-right panel), width share of the frame, aspect kept, shrunk to fit
/// the frame's height. Empty when the frame or the image has no area. The border lies outside it.
PixelRect pictureInPictureRect(glm::ivec2 frame, int imageWidth, int imageHeight, float topReservedPx = 0.0f,
                               const PictureInPictureSettings& settings = {});
/// Border thickness around the picture, pixels: 1 up to 539 rows, 2 at 720p, 3 at 1080p.
int pictureInPictureBorderPx(glm::ivec2 frame);

class PictureInPicture {
public:
    /// Loads shaders/pip.vert|frag from `shaderDir`. Needs the GL context current.
    static std::expected<std::unique_ptr<PictureInPicture>, std::string> create(
        const std::filesystem::path& shaderDir, const PictureInPictureSettings& settings = {});
    ~PictureInPicture();
    PictureInPicture(const PictureInPicture&) = delete;
    PictureInPicture& operator=(const PictureInPicture&) = delete;

    /// Uploads `image` if it is new, then draws it over framebuffer `target` (`size` pixels).
    /// Returns where it went (empty, drawing nothing, when the image is not valid()).
    PixelRect draw(const ImageView& image, glm::ivec2 size, std::uint32_t target, float topReservedPx = 0.0f);

    /// Texture uploads so far (a picture handed over again with the same serial is not uploaded).
    int uploads() const { return uploads_; }

private:
    PictureInPicture() = default;
    void upload(const ImageView& image);
    PictureInPictureSettings settings_;
    Shader shader_;
    std::uint32_t vao_ = 0, texture_ = 0;
    int texWidth_ = 0, texHeight_ = 0;
    std::int64_t serial_ = -1;
    int uploads_ = 0;
};

}  // namespace hd
