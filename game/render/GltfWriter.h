#pragma once
// writeGlb: ModelData -> a binary glTF 2.0 file (.glb, buffers and PNG images embedded).
// Used by the procedural asset generators in tools/assets.

#include <expected>
#include <filesystem>
#include <string>

#include "render/ModelData.h"

namespace hd {

/// Writes `model` as .glb (or .gltf with an embedded base64 buffer if the extension is .gltf).
std::expected<void, std::string> writeGltf(const ModelData& model, const std::filesystem::path& path);

}  // namespace hd
