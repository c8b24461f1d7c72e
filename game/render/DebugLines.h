#pragma once
// DebugLines: the renderer's implementation of the simulation's DebugDraw interface. Collects the
// lines a Simulation::drawDebug call describes; Renderer::renderLines draws them over the scene
// (depth-tested, unlit). F3 in the game, --debug-draw headless.

#include <vector>

#include <glm/vec3.hpp>

#include "sim/DebugDraw.h"

namespace hd {

class DebugLines final : public DebugDraw {
public:
    void line(const glm::vec3& from, const glm::vec3& to, const glm::vec3& rgb) override;
    void clear() { vertices_.clear(); }
    /// Adds every line of `other` (lines drawn on another thread, handed over as a copy).
    void append(const DebugLines& other) { vertices_.insert(vertices_.end(), other.vertices_.begin(), other.vertices_.end()); }
    bool empty() const { return vertices_.empty(); }
    /// Interleaved position (3 floats) and colour (3 floats), two vertices per line.
    const std::vector<float>& vertices() const { return vertices_; }

private:
    std::vector<float> vertices_;
};

}  // namespace hd
