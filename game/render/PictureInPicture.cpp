#include "render/PictureInPicture.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

namespace hd {

PixelRect pictureInPictureRect(glm::ivec2 frame, int imageWidth, int imageHeight, float topReservedPx,
                               const PictureInPictureSettings& s) {
    if (frame.x < 1 || frame.y < 1 || imageWidth < 1 || imageHeight < 1) return {};
    const float share = std::isfinite(s.widthShare) ? std::clamp(s.widthShare, 0.05f, 1.0f) : 0.28f;
    const float marginShare = std::isfinite(s.marginShare) ? std::clamp(s.marginShare, 0.0f, 0.2f) : 0.0f;
    const float top =
        std::isfinite(topReservedPx) ? std::clamp(topReservedPx, 0.0f, 0.5f * static_cast<float>(frame.y)) : 0.0f;
    const float W = static_cast<float>(frame.x), H = static_cast<float>(frame.y);
    const float margin = std::round(marginShare * W) + static_cast<float>(pictureInPictureBorderPx(frame));
    const float aspect = static_cast<float>(imageHeight) / static_cast<float>(imageWidth);
    float w = std::min(share * W, W - 2.0f * margin);
    float h = w * aspect;
    const float maxH = H - top - 2.0f * margin;
    if (h > maxH) {
        h = maxH;
        w = h / aspect;
    }
    PixelRect r;
    r.width = static_cast<int>(std::lround(w));
    r.height = static_cast<int>(std::lround(h));
    r.x = frame.x - static_cast<int>(margin) - r.width;
    r.y = static_cast<int>(std::lround(top + margin));
    if (r.width < 1 || r.height < 1) return {};
    return r;
}

int pictureInPictureBorderPx(glm::ivec2 frame) { return std::max(1, frame.y / 360); }

std::expected<std::unique_ptr<PictureInPicture>, std::string> PictureInPicture::create(
    const std::filesystem::path& shaderDir, const PictureInPictureSettings& settings) {
    std::unique_ptr<PictureInPicture> p(new PictureInPicture());
    p->settings_ = settings;
    auto shader = Shader::load(shaderDir, "pip");
    if (!shader) return std::unexpected(shader.error());
    p->shader_ = std::move(*shader);
    glGenVertexArrays(1, &p->vao_);  // core profile: a draw needs a bound VAO, even an empty one
    glGenTextures(1, &p->texture_);
    glBindTexture(GL_TEXTURE_2D, p->texture_);
    // Mipmaps: the picture is shown at about half its size, where its one-pixel overlay lines would
    // otherwise shimmer.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return p;
}

PictureInPicture::~PictureInPicture() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

void PictureInPicture::upload(const ImageView& image) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are tightly packed, 3 bytes a pixel
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    const GLenum format = image.order == PixelOrder::Bgr ? GL_BGR : GL_RGB;
    if (image.width == texWidth_ && image.height == texHeight_) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, format, GL_UNSIGNED_BYTE, image.pixels);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, format, GL_UNSIGNED_BYTE, image.pixels);
        texWidth_ = image.width;
        texHeight_ = image.height;
    }
    glGenerateMipmap(GL_TEXTURE_2D);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    serial_ = image.serial;
    ++uploads_;
}

PixelRect PictureInPicture::draw(const ImageView& image, glm::ivec2 size, std::uint32_t target, float topReservedPx) {
    if (!image.valid()) return {};
    const PixelRect r = pictureInPictureRect(size, image.width, image.height, topReservedPx, settings_);
    if (r.empty()) return {};
    if (image.serial < 0 || image.serial != serial_ || image.width != texWidth_ || image.height != texHeight_)
        upload(image);

    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_FALSE);
    // GL's window origin is the bottom-left; PixelRect's is the top-left.
    const int b = pictureInPictureBorderPx(size);
    const int glY = size.y - r.y - r.height;
    // Border: a cleared rectangle just larger than the picture, which the picture then covers.
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x - b, glY - b, r.width + 2 * b, r.height + 2 * b);
    glClearColor(settings_.borderColor.r, settings_.borderColor.g, settings_.borderColor.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    glViewport(r.x, glY, r.width, r.height);
    shader_.use();
    shader_.set("uImage", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glViewport(0, 0, size.x, size.y);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    return r;
}

}  // namespace hd
