#pragma once
// PNG output of rendered frames (screenshots, test artefacts) and simple pixel statistics the
// headless tests use to check what a person would see.

#include <expected>
#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "render/ModelData.h"

namespace hd {

/// Writes RGBA8 `image` as PNG. One-line error naming the file on failure.
std::expected<void, std::string> writePng(const ImageData& image, const std::filesystem::path& path);
/// Reads a PNG/JPEG as RGBA8.
std::expected<ImageData, std::string> readImage(const std::filesystem::path& path);

/// Mean linear-ish RGB (0..1, of the stored sRGB bytes) over the rectangle [x0,x1) x [y0,y1) given
/// as fractions 0..1 of the width and height, y from the top.
glm::vec3 meanColor(const ImageData& image, float x0, float y0, float x1, float y1);
/// Mean absolute per-channel difference of two same-sized images, 0..1; 1 if sizes differ.
float meanAbsDifference(const ImageData& a, const ImageData& b);

}  // namespace hd
