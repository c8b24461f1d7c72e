#include "render/MeshBuilder.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace hd {

namespace {
glm::vec3 xfPoint(const glm::mat4& xf, glm::vec3 p) { return glm::vec3(xf * glm::vec4(p, 1.0f)); }
std::uint32_t vcount(const MeshPrimitive& p) { return static_cast<std::uint32_t>(p.positions.size()); }
void pushVertex(MeshPrimitive& p, glm::vec3 pos, glm::vec2 uv) {
    p.positions.push_back(pos);
    p.normals.push_back(glm::vec3(0, 1, 0));
    p.uvs.push_back(uv);
}
void tri(MeshPrimitive& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    p.indices.insert(p.indices.end(), {a, b, c});
}
}  // namespace

void computeNormals(MeshPrimitive& p, std::size_t firstVertex, std::size_t firstIndex) {
    for (std::size_t i = firstVertex; i < p.normals.size(); ++i) p.normals[i] = glm::vec3(0.0f);
    for (std::size_t i = firstIndex; i + 2 < p.indices.size(); i += 3) {
        const auto a = p.indices[i], b = p.indices[i + 1], c = p.indices[i + 2];
        const glm::vec3 n = glm::cross(p.positions[b] - p.positions[a], p.positions[c] - p.positions[a]);
        p.normals[a] += n;
        p.normals[b] += n;
        p.normals[c] += n;
    }
    for (std::size_t i = firstVertex; i < p.normals.size(); ++i) {
        const float l = glm::length(p.normals[i]);
        p.normals[i] = l > 1e-12f ? p.normals[i] / l : glm::vec3(0, 1, 0);
    }
}

void addBox(MeshPrimitive& prim, const glm::mat4& xf, glm::vec3 h, float uvScale) {
    // Each face: normal axis, and two tangent axes (u, v) chosen so u x v = n (counter-clockwise).
    static const glm::vec3 kFaces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& f : kFaces) {
        const std::size_t v0 = prim.positions.size(), i0 = prim.indices.size();
        const glm::vec3 n = f[0], u = f[1], v = f[2];
        const float hu = glm::dot(glm::abs(u), h), hv = glm::dot(glm::abs(v), h), hn = glm::dot(glm::abs(n), h);
        const std::uint32_t base = vcount(prim);
        for (int k = 0; k < 4; ++k) {
            const float su = (k == 1 || k == 2) ? 1.0f : -1.0f;
            const float sv = (k >= 2) ? 1.0f : -1.0f;
            pushVertex(prim, xfPoint(xf, n * hn + u * (su * hu) + v * (sv * hv)),
                       glm::vec2((su + 1.0f) * hu, (sv + 1.0f) * hv) * uvScale);
        }
        tri(prim, base, base + 1, base + 2);
        tri(prim, base, base + 2, base + 3);
        computeNormals(prim, v0, i0);
    }
}

void addLathe(MeshPrimitive& prim, const glm::mat4& xf, const std::vector<glm::vec2>& profile, int segments) {
    if (profile.size() < 2 || segments < 3) return;
    const std::size_t v0 = prim.positions.size(), i0 = prim.indices.size();
    const std::uint32_t base = vcount(prim);
    const auto ring = static_cast<std::uint32_t>(segments + 1);
    for (std::size_t k = 0; k < profile.size(); ++k) {
        for (int s = 0; s <= segments; ++s) {
            const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
            const glm::vec3 p(profile[k].x, profile[k].y * std::cos(a), profile[k].y * std::sin(a));
            pushVertex(prim, xfPoint(xf, p), glm::vec2(static_cast<float>(s) / static_cast<float>(segments),
                                                       static_cast<float>(k) / static_cast<float>(profile.size() - 1)));
        }
    }
    for (std::uint32_t k = 0; k + 1 < profile.size(); ++k)
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
            const std::uint32_t a = base + k * ring + s, b = a + 1, c = a + ring, d = c + 1;
            tri(prim, a, b, d);
            tri(prim, a, d, c);
        }
    computeNormals(prim, v0, i0);
}

void addCylinderX(MeshPrimitive& prim, const glm::mat4& xf, float r, float hl, int segments) {
    addLathe(prim, xf, {{-hl, 0.0f}, {-hl, r}}, segments);
    addLathe(prim, xf, {{-hl, r}, {hl, r}}, segments);
    addLathe(prim, xf, {{hl, r}, {hl, 0.0f}}, segments);
}

void addTorusZ(MeshPrimitive& prim, const glm::mat4& xf, float R, float r, int ringSegments, int tubeSegments) {
    const std::size_t v0 = prim.positions.size(), i0 = prim.indices.size();
    const std::uint32_t base = vcount(prim);
    const auto ring = static_cast<std::uint32_t>(tubeSegments + 1);
    for (int i = 0; i <= ringSegments; ++i) {
        const float a = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(ringSegments);
        for (int j = 0; j <= tubeSegments; ++j) {
            const float b = glm::two_pi<float>() * static_cast<float>(j) / static_cast<float>(tubeSegments);
            const float rr = R + r * std::cos(b);
            pushVertex(prim, xfPoint(xf, glm::vec3(rr * std::cos(a), rr * std::sin(a), r * std::sin(b))),
                       glm::vec2(static_cast<float>(i) / static_cast<float>(ringSegments), static_cast<float>(j) / static_cast<float>(tubeSegments)));
        }
    }
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(ringSegments); ++i)
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(tubeSegments); ++j) {
            const std::uint32_t a = base + i * ring + j, b = a + ring, c = a + 1, d = b + 1;
            tri(prim, a, b, d);
            tri(prim, a, d, c);
        }
    computeNormals(prim, v0, i0);
}

void addLoft(MeshPrimitive& prim, const glm::mat4& xf, const std::vector<LoftSection>& sections, int ringPoints,
             bool openTop, bool openBottom) {
    if (sections.size() < 2 || ringPoints < 8) return;
    // Cross-section: a superellipse |x/a|^n + |y/b|^n = 1; n = 2 is an ellipse, large n a box.
    auto ringPoint = [](const LoftSection& s, float t) {
        const float n = 2.0f + (1.0f - std::clamp(s.round, 0.0f, 1.0f)) * 10.0f;
        const float c = std::cos(t), si = std::sin(t);
        const float x = std::copysign(std::pow(std::fabs(c), 2.0f / n), c);
        const float y = std::copysign(std::pow(std::fabs(si), 2.0f / n), si);
        const float cy = 0.5f * (s.bottom + s.top), hy = 0.5f * (s.top - s.bottom);
        return glm::vec3(x * s.halfWidth, cy + y * hy, s.z);
    };
    const std::size_t v0 = prim.positions.size(), i0 = prim.indices.size();
    const std::uint32_t base = vcount(prim);
    const auto ring = static_cast<std::uint32_t>(ringPoints + 1);
    for (std::size_t k = 0; k < sections.size(); ++k)
        for (int s = 0; s <= ringPoints; ++s) {
            const float t = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(ringPoints);
            pushVertex(prim, xfPoint(xf, ringPoint(sections[k], t)),
                       glm::vec2(static_cast<float>(s) / static_cast<float>(ringPoints), sections[k].z));
        }
    for (std::uint32_t k = 0; k + 1 < sections.size(); ++k)
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(ringPoints); ++s) {
            const float mid = glm::two_pi<float>() * (static_cast<float>(s) + 0.5f) / static_cast<float>(ringPoints);
            if (openTop && std::fabs(mid - glm::half_pi<float>()) < glm::quarter_pi<float>()) continue;
            if (openBottom && std::fabs(mid - 3.0f * glm::half_pi<float>()) < glm::quarter_pi<float>()) continue;
            const std::uint32_t a = base + k * ring + s, b = a + 1, c = a + ring, d = c + 1;
            // Ring runs counter-clockwise seen from +z; with z increasing, (a, b, d) faces outwards.
            tri(prim, a, b, d);
            tri(prim, a, d, c);
        }
    computeNormals(prim, v0, i0);
    // End caps as separate flat fans.
    for (int end = 0; end < (openTop || openBottom ? 0 : 2); ++end) {
        const auto& s = end == 0 ? sections.front() : sections.back();
        const std::size_t cv = prim.positions.size(), ci = prim.indices.size();
        const std::uint32_t centre = vcount(prim);
        pushVertex(prim, xfPoint(xf, glm::vec3(0.0f, 0.5f * (s.bottom + s.top), s.z)), glm::vec2(0.5f));
        for (int p = 0; p <= ringPoints; ++p) {
            const float t = glm::two_pi<float>() * static_cast<float>(p) / static_cast<float>(ringPoints);
            pushVertex(prim, xfPoint(xf, ringPoint(s, t)), glm::vec2(0.5f));
        }
        for (std::uint32_t p = 0; p < static_cast<std::uint32_t>(ringPoints); ++p) {
            if (end == 0) tri(prim, centre, centre + 2 + p, centre + 1 + p);
            else tri(prim, centre, centre + 1 + p, centre + 2 + p);
        }
        computeNormals(prim, cv, ci);
    }
}

}  // namespace hd

namespace hd {

void mirrorX(MeshPrimitive& p, std::size_t firstVertex, std::size_t firstIndex) {
    for (std::size_t i = firstVertex; i < p.positions.size(); ++i) {
        p.positions[i].x = -p.positions[i].x;
        p.normals[i].x = -p.normals[i].x;
    }
    for (std::size_t i = firstIndex; i + 2 < p.indices.size(); i += 3) std::swap(p.indices[i + 1], p.indices[i + 2]);
}

int addMaterial(ModelData& m, std::string name, glm::vec4 baseColor, float metallic, float roughness, glm::vec3 emissive,
                bool blend, int texture) {
    Material mat;
    mat.name = std::move(name);
    mat.baseColor = baseColor;
    mat.metallic = metallic;
    mat.roughness = roughness;
    mat.emissive = emissive;
    mat.blend = blend;
    mat.baseColorTexture = texture;
    m.materials.push_back(std::move(mat));
    return static_cast<int>(m.materials.size() - 1);
}

int addNode(ModelData& m, std::string name, int parent, glm::vec3 translation, int mesh, glm::quat rotation) {
    Node n;
    n.name = std::move(name);
    n.translation = translation;
    n.rotation = rotation;
    n.mesh = mesh;
    n.parent = parent;
    m.nodes.push_back(std::move(n));
    const int index = static_cast<int>(m.nodes.size() - 1);
    if (parent >= 0) m.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
    else m.roots.push_back(index);
    return index;
}

}  // namespace hd
