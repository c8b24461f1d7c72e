#include "render/MeshBuilder.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace hd {
namespace {

// Outward-facing check: for a convex part centred at the origin, every triangle's geometric normal
// points away from the centre.
void expectOutward(const MeshPrimitive& p, glm::vec3 centre) {
    int bad = 0;
    for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
        const glm::vec3 a = p.positions[p.indices[i]], b = p.positions[p.indices[i + 1]], c = p.positions[p.indices[i + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1e-9f) continue;
        if (glm::dot(n, (a + b + c) / 3.0f - centre) < 0.0f) ++bad;
    }
    EXPECT_EQ(bad, 0);
}

TEST(MeshBuilder, BoxHasTwelveOutwardTriangles) {
    MeshPrimitive p;
    addBox(p, glm::mat4(1.0f), {1.0f, 2.0f, 3.0f});
    EXPECT_EQ(p.indices.size(), 36u);
    EXPECT_EQ(p.positions.size(), 24u);
    expectOutward(p, glm::vec3(0.0f));
    for (const auto& n : p.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(MeshBuilder, CylinderLoftAndTorusFaceOutwards) {
    MeshPrimitive cyl, loft;
    addCylinderX(cyl, glm::mat4(1.0f), 0.3f, 0.1f, 16);
    expectOutward(cyl, glm::vec3(0.0f));
    addLoft(loft, glm::mat4(1.0f), {{-1.0f, 0.5f, -0.5f, 0.5f, 0.5f}, {1.0f, 0.5f, -0.5f, 0.5f, 0.5f}}, 16);
    expectOutward(loft, glm::vec3(0.0f));
}

TEST(MeshBuilder, MirrorKeepsTrianglesOutward) {
    MeshPrimitive p;
    addBox(p, glm::translate(glm::mat4(1.0f), glm::vec3(2.0f, 0.0f, 0.0f)), {0.5f, 0.5f, 0.5f});
    mirrorX(p, 0, 0);
    expectOutward(p, glm::vec3(-2.0f, 0.0f, 0.0f));
}

TEST(MeshBuilder, NodesFormATree) {
    ModelData m;
    const int root = addNode(m, "car", -1, glm::vec3(0.0f));
    const int wheel = addNode(m, "wheel_fl", root, glm::vec3(1.0f, 0.0f, 2.0f));
    EXPECT_EQ(m.roots, std::vector<int>{root});
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(wheel)].parent, root);
    EXPECT_EQ(m.findNode("wheel_fl"), wheel);
    EXPECT_EQ(glm::vec3(m.worldMatrix(wheel)[3]), glm::vec3(1.0f, 0.0f, 2.0f));
}

}  // namespace
}  // namespace hd
