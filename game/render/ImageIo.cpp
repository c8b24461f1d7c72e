#include "render/ImageIo.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <stb_image.h>
#include <stb_image_write.h>

namespace hd {

std::expected<void, std::string> writePng(const ImageData& image, const std::filesystem::path& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
        return std::unexpected(path.string() + ": image to write is empty or inconsistent");
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    if (!stbi_write_png(path.string().c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
        return std::unexpected(path.string() + ": could not write PNG (directory missing or not writable?)");
    return {};
}

std::expected<ImageData, std::string> readImage(const std::filesystem::path& path) {
    int w = 0, h = 0, c = 0;
    unsigned char* p = stbi_load(path.string().c_str(), &w, &h, &c, 4);
    if (!p) return std::unexpected(path.string() + ": not a readable image");
    ImageData img;
    img.width = w;
    img.height = h;
    img.rgba.assign(p, p + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    stbi_image_free(p);
    return img;
}

glm::vec3 meanColor(const ImageData& img, float x0, float y0, float x1, float y1) {
    const int ax = std::clamp(static_cast<int>(x0 * static_cast<float>(img.width)), 0, img.width);
    const int bx = std::clamp(static_cast<int>(x1 * static_cast<float>(img.width)), 0, img.width);
    const int ay = std::clamp(static_cast<int>(y0 * static_cast<float>(img.height)), 0, img.height);
    const int by = std::clamp(static_cast<int>(y1 * static_cast<float>(img.height)), 0, img.height);
    glm::dvec3 sum(0.0);
    std::size_t n = 0;
    for (int y = ay; y < by; ++y)
        for (int x = ax; x < bx; ++x) {
            const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4];
            sum += glm::dvec3(p[0], p[1], p[2]);
            ++n;
        }
    return n ? glm::vec3(sum / (255.0 * static_cast<double>(n))) : glm::vec3(0.0f);
}

float meanAbsDifference(const ImageData& a, const ImageData& b) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size() || a.rgba.empty()) return 1.0f;
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        if (i % 4 != 3) sum += static_cast<std::uint64_t>(std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    return static_cast<float>(static_cast<double>(sum) / (255.0 * static_cast<double>(a.rgba.size() / 4 * 3)));
}

}  // namespace hd
