#pragma once
// ModelData: a glTF scene on the CPU — meshes, materials, decoded images and the node hierarchy.
// Produced by loadGltf (GltfLoader.h) or by the procedural generators (MeshBuilder.h), consumed by
// GpuModel::upload and by writeGlb. No GL in here, so it is unit-tested without a context.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace hd {

/// One triangle list with one material. Attributes are per vertex, all the same length.
struct MeshPrimitive {
    std::vector<glm::vec3> positions;   ///< metres, in the owning node's frame
    std::vector<glm::vec3> normals;     ///< unit length
    std::vector<glm::vec2> uvs;         ///< texture coordinates (may be all 0)
    std::vector<std::uint32_t> indices; ///< triangle list, 3 per triangle
    int material = -1;                  ///< index into ModelData::materials, -1 = default grey
};

struct Mesh {
    std::string name;
    std::vector<MeshPrimitive> primitives;
};

struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};     ///< linear RGBA base colour factor
    int baseColorTexture = -1;     ///< index into ModelData::images, -1 = none
    float metallic = 0.0f;         ///< 0..1
    float roughness = 0.8f;        ///< 0..1; shading approximates it with a specular exponent
    glm::vec3 emissive{0.0f};      ///< linear RGB added unlit (lights)
    bool blend = false;            ///< alpha blended (glass)
};

/// RGBA8, rows top to bottom as stored in the file.
struct ImageData {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

struct Node {
    std::string name;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    int mesh = -1;              ///< index into ModelData::meshes, -1 = none
    int parent = -1;            ///< -1 for a root
    std::vector<int> children;  ///< indices into ModelData::nodes

    /// T * R * S, the glTF local transform.
    glm::mat4 localMatrix() const;
};

struct ModelData {
    std::vector<Node> nodes;
    std::vector<int> roots;  ///< nodes of the default scene
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<ImageData> images;
    std::vector<std::string> warnings;  ///< unsupported optional features that were skipped, one line each

    /// Index of the first node with this name, or -1.
    int findNode(std::string_view name) const;
    /// Node-to-model transform (product of the local transforms up to the root).
    glm::mat4 worldMatrix(int node) const;
    /// Axis-aligned bounds of every vertex in model space; false if there is no geometry.
    bool bounds(glm::vec3& lo, glm::vec3& hi) const;
    /// Total triangles over all primitives.
    std::size_t triangleCount() const;
};

}  // namespace hd
