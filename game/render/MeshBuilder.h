#pragma once
// MeshBuilder: small procedural geometry helpers used by the asset generators (tools/assets) and
// the track mesh builder. Everything appends triangles to a MeshPrimitive, transformed by `xf`.
// Normals are computed from the triangles of each added part (smooth within a part, hard between parts).

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "render/ModelData.h"

namespace hd {

/// Box with half extents `half` centred at the origin of `xf`; flat faces; uv in metres * uvScale.
void addBox(MeshPrimitive& prim, const glm::mat4& xf, glm::vec3 half, float uvScale = 1.0f);

/// Surface of revolution about the local X axis. `profile` holds (x, radius) pairs in order; the
/// surface faces outwards when x increases along the profile with positive radius.
void addLathe(MeshPrimitive& prim, const glm::mat4& xf, const std::vector<glm::vec2>& profile, int segments);

/// Closed cylinder along local X from -halfLength to +halfLength.
void addCylinderX(MeshPrimitive& prim, const glm::mat4& xf, float radius, float halfLength, int segments);

/// Torus about the local Z axis (a steering-wheel rim): ring radius R, tube radius r.
void addTorusZ(MeshPrimitive& prim, const glm::mat4& xf, float ringRadius, float tubeRadius, int ringSegments, int tubeSegments);

/// One cross-section of a loft: a rounded rectangle at position z (local), half width, bottom and
/// top heights, and a corner roundness 0 (square) .. 1 (ellipse).
struct LoftSection {
    float z = 0.0f;
    float halfWidth = 1.0f;
    float bottom = 0.0f;
    float top = 1.0f;
    float round = 0.4f;
};
/// Lofts cross-sections (increasing z) into a closed smooth body with flat end caps. With
/// `openTop`, the upper quarter of the ring and the caps are left out (a tub, e.g. the cabin's
/// waist, so the cockpit camera can see out); `openBottom` likewise leaves out the lower quarter.
void addLoft(MeshPrimitive& prim, const glm::mat4& xf, const std::vector<LoftSection>& sections, int ringPoints,
             bool openTop = false, bool openBottom = false);

/// Recomputes smooth normals for vertices from `firstVertex` on, using triangles from `firstIndex` on.
void computeNormals(MeshPrimitive& prim, std::size_t firstVertex, std::size_t firstIndex);

}  // namespace hd

namespace hd {
/// Mirrors the vertices from `firstVertex` on across the X = 0 plane, keeping triangles facing outwards.
void mirrorX(MeshPrimitive& prim, std::size_t firstVertex, std::size_t firstIndex);
/// A new material appended to `model`; returns its index.
int addMaterial(ModelData& model, std::string name, glm::vec4 baseColor, float metallic, float roughness,
                glm::vec3 emissive = glm::vec3(0.0f), bool blend = false, int texture = -1);
/// A node appended to `model` (child of `parent`, or a root if parent < 0); returns its index.
int addNode(ModelData& model, std::string name, int parent, glm::vec3 translation, int mesh = -1,
            glm::quat rotation = glm::quat(1, 0, 0, 0));
}  // namespace hd
