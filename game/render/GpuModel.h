#pragma once
// GpuModel: a ModelData uploaded to OpenGL (one VAO per primitive, one texture per image). The node
// hierarchy is kept so callers can override node transforms (wheels, steering wheel) per frame.
// Needs a current GL context; destroy it while that context is still current.

#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <vector>

#include "render/ModelData.h"

namespace hd {

class GpuModel {
public:
    struct Primitive {
        std::uint32_t vao = 0, vbo = 0, ibo = 0;
        int indexCount = 0;
        int material = -1;
    };
    /// Uploads `data`. Fails with one line if GL runs out of memory or the data is inconsistent.
    static std::expected<std::unique_ptr<GpuModel>, std::string> upload(const ModelData& data);
    ~GpuModel();
    GpuModel(const GpuModel&) = delete;
    GpuModel& operator=(const GpuModel&) = delete;

    /// Model-space matrix of every node. `locals`, if given, replaces the nodes' local transforms
    /// (same size as nodes()); pass defaultLocals() modified where needed.
    void nodeMatrices(const glm::mat4& root, const std::vector<glm::mat4>* locals, std::vector<glm::mat4>& out) const;
    /// The nodes' own local transforms from the file.
    std::vector<glm::mat4> defaultLocals() const;

    const std::vector<Node>& nodes() const { return nodes_; }
    const std::vector<int>& roots() const { return roots_; }
    const std::vector<std::vector<Primitive>>& meshes() const { return meshes_; }
    const std::vector<Material>& materials() const { return materials_; }
    /// GL texture of image i, 0 if the image was unusable.
    std::uint32_t texture(int image) const;
    int findNode(std::string_view name) const;
    /// True if node i is reachable from the scene's roots (only those are drawn).
    bool inScene(int i) const { return i >= 0 && i < static_cast<int>(inScene_.size()) && inScene_[static_cast<std::size_t>(i)]; }

private:
    GpuModel() = default;
    std::vector<Node> nodes_;
    std::vector<int> roots_;
    std::vector<std::vector<Primitive>> meshes_;
    std::vector<Material> materials_;
    std::vector<std::uint32_t> textures_;
    std::vector<char> inScene_;
};

}  // namespace hd
