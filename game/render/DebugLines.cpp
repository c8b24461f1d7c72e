#include "render/DebugLines.h"

#include <cmath>

namespace hd {

void DebugLines::line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // A NaN from a broken state must not reach the GPU buffers: drop the line.
    if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z + c.x + c.y + c.z)) return;
    vertices_.insert(vertices_.end(), {a.x, a.y, a.z, c.r, c.g, c.b, b.x, b.y, b.z, c.r, c.g, c.b});
}

}  // namespace hd
