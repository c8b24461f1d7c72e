#pragma once
// loadGltf: glTF 2.0 (.gltf with external or embedded buffers, .glb) -> ModelData, on the CPU.
// Never throws; any failure is one line "<file>: <what was wrong>". Unsupported optional features
// (non-triangle primitives, extensions that are only "used") are skipped and listed in
// ModelData::warnings; a missing texture image degrades to the material's base colour, with a warning.

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

#include "render/ModelData.h"

namespace hd {

struct GltfLoadOptions {
    bool missingTextureIsError = false;  ///< true: a texture that cannot be loaded fails the load
};

std::expected<ModelData, std::string> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options = {});

/// The same from a file's bytes (.gltf text or .glb, told apart by the "glTF" magic); `source`
/// names it in messages. Nothing is read from disk: a buffer or image in an external file counts
/// as missing (data: URIs and the .glb's own buffer work). The fuzz target tests/fuzz/gltf uses it.
std::expected<ModelData, std::string> loadGltfFromMemory(std::string_view bytes, const std::string& source,
                                                         const GltfLoadOptions& options = {});

}  // namespace hd
