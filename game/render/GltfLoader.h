#pragma once
// loadGltf: glTF 2.0 (.gltf with external or embedded buffers, .glb) -> ModelData, on the CPU.
// Never throws; any failure is one line "<file>: <what was wrong>". Unsupported optional features
// (non-triangle primitives, extensions that are only "used") are skipped and listed in
// ModelData::warnings; a missing texture image degrades to the material's base colour, with a warning.

#include <expected>
#include <filesystem>
#include <string>

#include "render/ModelData.h"

namespace hd {

struct GltfLoadOptions {
    bool missingTextureIsError = false;  ///< true: a texture that cannot be loaded fails the load
};

std::expected<ModelData, std::string> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace hd
