#pragma once
// DebugDraw: the simulation describes what it knows (wheel rays, contact surfaces, velocity, where it
// thinks the car is on the track) as coloured lines; the renderer implements this in GL, tests record
// the calls. Simulation::drawDebug() is the only caller.

#include <glm/vec3.hpp>

namespace hd {

class DebugDraw {
public:
    virtual ~DebugDraw() = default;
    /// A line segment in world coordinates (m); rgb components 0..1.
    virtual void line(const glm::vec3& from, const glm::vec3& to, const glm::vec3& rgb) = 0;
};

}  // namespace hd
