#include "render/ModelData.h"

#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace hd {

glm::mat4 Node::localMatrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

int ModelData::findNode(std::string_view name) const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == name) return static_cast<int>(i);
    return -1;
}

glm::mat4 ModelData::worldMatrix(int node) const {
    glm::mat4 m(1.0f);
    // The loader rejects cycles, so walking up terminates; the bound is a belt for hand-made data.
    for (std::size_t guard = 0; node >= 0 && node < static_cast<int>(nodes.size()) && guard <= nodes.size(); ++guard) {
        m = nodes[static_cast<std::size_t>(node)].localMatrix() * m;
        node = nodes[static_cast<std::size_t>(node)].parent;
    }
    return m;
}

bool ModelData::bounds(glm::vec3& lo, glm::vec3& hi) const {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = -lo;
    bool any = false;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].mesh < 0) continue;
        const glm::mat4 m = worldMatrix(static_cast<int>(n));
        for (const auto& p : meshes[static_cast<std::size_t>(nodes[n].mesh)].primitives)
            for (const auto& v : p.positions) {
                const glm::vec3 w = glm::vec3(m * glm::vec4(v, 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
                any = true;
            }
    }
    return any;
}

std::size_t ModelData::triangleCount() const {
    std::size_t n = 0;
    for (const auto& m : meshes)
        for (const auto& p : m.primitives) n += p.indices.size() / 3;
    return n;
}

}  // namespace hd
