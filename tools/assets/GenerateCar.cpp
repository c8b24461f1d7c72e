// generate_car: writes the default compact car as glTF 2.0 (binary).
//
// The geometry matches the simulation's CarSettings (game/sim/CarSettings.h): origin at the chassis
// centre of mass, 0.55 m above the ground; +Z forward, +X to the driver's left (left-hand drive);
// wheelbase 2.62 m split 40/60 about the centre of mass (60 % front weight), track 1.54 m, 205/55 R16
// wheels (radius 0.316 m), body 4.26 x 1.79 m. Nodes the game animates: wheel_fl, wheel_fr,
// wheel_rl, wheel_rr (roll about X) and steering_wheel (turns about its local Z).

#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "render/GltfWriter.h"
#include "render/MeshBuilder.h"

using namespace hd;

namespace {

constexpr float kCogHeight = 0.55f;
constexpr float kWheelRadius = 0.316f;
constexpr float kFrontAxleZ = 2.62f * 0.4f;
constexpr float kRearAxleZ = -2.62f * 0.6f;
constexpr float kHalfTrack = 0.77f;
constexpr float kWheelY = kWheelRadius - kCogHeight;

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }
glm::mat4 at(glm::vec3 p, float rotXRad) {
    return glm::rotate(at(p), rotXRad, glm::vec3(1, 0, 0));
}

// A small grille texture: dark horizontal slats, to exercise base-colour textures.
ImageData grilleTexture() {
    ImageData img;
    img.name = "grille";
    img.width = img.height = 16;
    img.rgba.resize(16 * 16 * 4);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool slat = (y % 4) < 2;
            const std::uint8_t v = slat ? 40 : 150;
            std::uint8_t* p = &img.rgba[static_cast<std::size_t>(y * 16 + x) * 4];
            p[0] = p[1] = p[2] = v;
            p[3] = 255;
        }
    return img;
}

// One wheel (tyre, rim with five spokes, hub) for the left side; outer face towards +X.
Mesh wheelMesh(const std::string& name, int tyreMat, int rimMat, int hubMat, bool mirror) {
    Mesh mesh;
    mesh.name = name;
    MeshPrimitive tyre, rim, hub;
    tyre.material = tyreMat;
    rim.material = rimMat;
    hub.material = hubMat;
    const float hw = 0.1025f;  // 205 mm
    // Tyre: a rounded section of revolution, closed on the inner side.
    addLathe(tyre, glm::mat4(1.0f),
             {{-hw + 0.01f, 0.0f}, {-hw + 0.01f, 0.21f}, {-hw, 0.24f}, {-hw - 0.004f, 0.28f}, {-hw + 0.01f, 0.305f},
              {-hw + 0.03f, kWheelRadius}, {hw - 0.03f, kWheelRadius}, {hw - 0.01f, 0.305f}, {hw + 0.004f, 0.28f},
              {hw, 0.24f}, {hw - 0.01f, 0.215f}},
             40);
    // Rim: barrel and an outer lip, dished towards the hub.
    addLathe(rim, glm::mat4(1.0f), {{hw - 0.01f, 0.215f}, {hw - 0.03f, 0.2f}, {hw - 0.06f, 0.19f}}, 32);
    addLathe(hub, glm::mat4(1.0f), {{hw - 0.06f, 0.19f}, {hw - 0.065f, 0.0f}}, 24);  // dark wheel well behind spokes
    for (int s = 0; s < 5; ++s) {
        const float a = 6.2831853f * static_cast<float>(s) / 5.0f;
        glm::mat4 xf = glm::rotate(glm::mat4(1.0f), a, glm::vec3(1, 0, 0));
        xf = glm::translate(xf, glm::vec3(hw - 0.045f, 0.105f, 0.0f));
        addBox(rim, xf, glm::vec3(0.015f, 0.09f, 0.022f));
    }
    addCylinderX(rim, at(glm::vec3(hw - 0.04f, 0, 0)), 0.055f, 0.02f, 20);
    if (mirror) {
        mirrorX(tyre, 0, 0);
        mirrorX(rim, 0, 0);
        mirrorX(hub, 0, 0);
    }
    mesh.primitives = {std::move(tyre), std::move(rim), std::move(hub)};
    return mesh;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: generate_car OUT.glb\n");
        return 2;
    }
    ModelData m;
    m.images.push_back(grilleTexture());
    const int paint = addMaterial(m, "paint", {0.62f, 0.04f, 0.03f, 1.0f}, 0.3f, 0.3f);
    const int trim = addMaterial(m, "trim", {0.03f, 0.03f, 0.035f, 1.0f}, 0.0f, 0.7f);
    const int glass = addMaterial(m, "glass", {0.05f, 0.08f, 0.11f, 0.35f}, 0.0f, 0.05f, glm::vec3(0.0f), true);
    const int chrome = addMaterial(m, "rim", {0.75f, 0.75f, 0.78f, 1.0f}, 0.9f, 0.25f);
    const int tyreMat = addMaterial(m, "tyre", {0.025f, 0.025f, 0.025f, 1.0f}, 0.0f, 0.9f);
    const int headlight = addMaterial(m, "headlight", {0.9f, 0.9f, 0.85f, 1.0f}, 0.0f, 0.1f, {0.9f, 0.88f, 0.75f});
    const int taillight = addMaterial(m, "taillight", {0.5f, 0.02f, 0.02f, 1.0f}, 0.0f, 0.2f, {0.7f, 0.02f, 0.02f});
    const int interior = addMaterial(m, "interior", {0.08f, 0.08f, 0.09f, 1.0f}, 0.0f, 0.85f);
    const int grille = addMaterial(m, "grille", {1.0f, 1.0f, 1.0f, 1.0f}, 0.2f, 0.6f, glm::vec3(0.0f), false, 0);
    const int plate = addMaterial(m, "plate", {0.85f, 0.85f, 0.8f, 1.0f}, 0.0f, 0.5f);

    // --- Body: lower shell, greenhouse (glass), roof, pillars, lights, bumpers.
    Mesh body;
    body.name = "body";
    MeshPrimitive shell, black, windows, lightsF, lightsR, grilleP, plates;
    shell.material = paint;
    black.material = trim;
    windows.material = glass;
    lightsF.material = headlight;
    lightsR.material = taillight;
    grilleP.material = grille;
    plates.material = plate;
    // Lower body, y relative to the centre of mass: bottom above the wheel centres so the wheels show
    // in their arches; a dark sill and floor close the gap below.
    // Three pieces: closed tail and nose, and an open-topped tub around the cabin so the cockpit
    // camera looks out through the glass instead of at the inside of a lid.
    const LoftSection tail0{-2.13f, 0.80f, -0.18f, 0.46f, 0.45f}, tail1{-2.02f, 0.875f, -0.2f, 0.56f, 0.35f},
        tail2{-1.6f, 0.895f, -0.2f, 0.6f, 0.3f}, mid0{-0.5f, 0.895f, -0.2f, 0.59f, 0.3f}, mid1{0.5f, 0.895f, -0.2f, 0.56f, 0.3f},
        nose0{1.0f, 0.892f, -0.2f, 0.53f, 0.3f}, nose1{1.8f, 0.87f, -0.2f, 0.42f, 0.35f},
        nose2{2.06f, 0.81f, -0.2f, 0.3f, 0.45f}, nose3{2.13f, 0.72f, -0.16f, 0.2f, 0.55f};
    addLoft(shell, glm::mat4(1.0f), {tail0, tail1, tail2}, 28);
    addLoft(shell, glm::mat4(1.0f), {tail2, mid0, mid1, nose0}, 28, /*openTop=*/true);
    addLoft(shell, glm::mat4(1.0f), {nose0, nose1, nose2, nose3}, 28);
    // Greenhouse: glass all round; the roof and pillars in paint sit on top.
    addLoft(windows, glm::mat4(1.0f),
            {{-1.78f, 0.80f, 0.48f, 0.62f, 0.35f},
             {-1.5f, 0.76f, 0.48f, 0.9f, 0.35f},
             {-0.9f, 0.74f, 0.48f, 0.95f, 0.35f},
             {0.2f, 0.74f, 0.48f, 0.95f, 0.35f},
             {1.0f, 0.80f, 0.48f, 0.57f, 0.35f}},
            24, /*openTop=*/false, /*openBottom=*/true);
    addLoft(shell, glm::mat4(1.0f),
            {{-1.42f, 0.70f, 0.89f, 0.955f, 0.5f}, {-0.9f, 0.71f, 0.9f, 0.97f, 0.5f}, {0.15f, 0.71f, 0.9f, 0.97f, 0.5f},
             {0.3f, 0.69f, 0.89f, 0.95f, 0.5f}},
            20);
    for (float side : {1.0f, -1.0f}) {
        // B-pillar and C-pillar (vertical-ish), A-pillar following the windscreen.
        addBox(shell, at({side * 0.745f, 0.72f, -0.35f}), {0.012f, 0.23f, 0.05f});
        addBox(shell, glm::rotate(at({side * 0.775f, 0.76f, -1.63f}), 0.785f, glm::vec3(1, 0, 0)), {0.014f, 0.21f, 0.08f});
        addBox(shell, glm::rotate(at({side * 0.765f, 0.725f, 0.6f}), -1.04f, glm::vec3(1, 0, 0)), {0.014f, 0.405f, 0.035f});
        // Mirrors.
        addBox(black, at({side * 0.95f, 0.6f, 0.72f}), {0.07f, 0.05f, 0.04f});
        // Lights.
        addBox(lightsF, at({side * 0.6f, 0.26f, 2.06f}, -0.3f), {0.16f, 0.05f, 0.05f});
        addBox(lightsR, at({side * 0.66f, 0.38f, -2.1f}), {0.15f, 0.06f, 0.04f});
        // Sills between the wheel arches and arch liners.
        addBox(black, at({side * 0.86f, -0.27f, -0.26f}), {0.04f, 0.08f, 0.95f});
    }
    addBox(grilleP, at({0.0f, 0.05f, 2.125f}), {0.42f, 0.09f, 0.02f});
    addBox(black, at({0.0f, -0.22f, 2.0f}), {0.76f, 0.08f, 0.12f});   // front bumper
    addBox(black, at({0.0f, -0.2f, -2.06f}), {0.8f, 0.08f, 0.08f}); // rear bumper
    addBox(black, at({0.0f, -0.3f, -0.26f}), {0.82f, 0.06f, 1.6f});   // floor
    addBox(plates, at({0.0f, -0.12f, 2.16f}), {0.26f, 0.055f, 0.008f});
    addBox(plates, at({0.0f, 0.14f, -2.145f}), {0.26f, 0.055f, 0.008f});
    body.primitives = {std::move(shell), std::move(black), std::move(windows), std::move(lightsF),
                       std::move(lightsR), std::move(grilleP), std::move(plates)};
    // Glass last in the list so viewers that ignore alpha order still draw it over the interior.
    std::swap(body.primitives[2], body.primitives.back());
    m.meshes.push_back(std::move(body));
    const int bodyMesh = 0;

    // --- Interior: seats and dashboard, seen through the glass and from the cockpit camera.
    Mesh cabin;
    cabin.name = "interior";
    MeshPrimitive in;
    in.material = interior;
    for (float side : {1.0f, -1.0f}) {
        addBox(in, at({side * 0.37f, 0.0f, -0.45f}), {0.24f, 0.07f, 0.25f});                  // seat cushion
        addBox(in, glm::rotate(at({side * 0.37f, 0.32f, -0.74f}), -0.2f, glm::vec3(1, 0, 0)), {0.23f, 0.3f, 0.06f});
    }
    addBox(in, at({0.0f, 0.05f, -1.35f}), {0.7f, 0.08f, 0.3f});   // rear bench
    addBox(in, at({0.0f, 0.42f, 0.75f}), {0.72f, 0.09f, 0.22f});  // dashboard
    addBox(in, at({0.0f, -0.1f, -0.4f}), {0.84f, 0.02f, 1.1f});   // carpet over the tub floor
    for (float side : {1.0f, -1.0f})
        addBox(in, at({side * 0.86f, 0.3f, -0.4f}), {0.02f, 0.26f, 1.05f});  // door cards
    addBox(in, at({0.37f, 0.3f, 0.5f}), {0.04f, 0.04f, 0.16f});  // steering column
    cabin.primitives = {std::move(in)};
    m.meshes.push_back(std::move(cabin));
    const int cabinMesh = 1;

    // --- Wheels.
    m.meshes.push_back(wheelMesh("wheel_left", tyreMat, chrome, trim, false));
    m.meshes.push_back(wheelMesh("wheel_right", tyreMat, chrome, trim, true));
    const int wheelLeft = 2, wheelRight = 3;

    // --- Steering wheel: rim, three spokes, boss; lies in its node's XY plane, column along Z.
    Mesh sw;
    sw.name = "steering_wheel";
    MeshPrimitive swp;
    swp.material = trim;
    addTorusZ(swp, glm::mat4(1.0f), 0.185f, 0.017f, 36, 8);
    addBox(swp, at({0.09f, 0.0f, 0.0f}), {0.09f, 0.018f, 0.008f});
    addBox(swp, at({-0.09f, 0.0f, 0.0f}), {0.09f, 0.018f, 0.008f});
    addBox(swp, at({0.0f, -0.09f, 0.0f}), {0.02f, 0.09f, 0.008f});
    addCylinderX(swp, glm::rotate(glm::mat4(1.0f), 1.5708f, glm::vec3(0, 1, 0)), 0.05f, 0.025f, 16);
    sw.primitives = {std::move(swp)};
    m.meshes.push_back(std::move(sw));
    const int swMesh = 4;

    const int root = addNode(m, "car", -1, glm::vec3(0.0f));
    addNode(m, "body", root, glm::vec3(0.0f), bodyMesh);
    addNode(m, "interior", root, glm::vec3(0.0f), cabinMesh);
    addNode(m, "wheel_fl", root, {kHalfTrack, kWheelY, kFrontAxleZ}, wheelLeft);
    addNode(m, "wheel_fr", root, {-kHalfTrack, kWheelY, kFrontAxleZ}, wheelRight);
    addNode(m, "wheel_rl", root, {kHalfTrack, kWheelY, kRearAxleZ}, wheelLeft);
    addNode(m, "wheel_rr", root, {-kHalfTrack, kWheelY, kRearAxleZ}, wheelRight);
    // Column raked 22 degrees: the top of the rim leans away from the driver.
    addNode(m, "steering_wheel", root, {0.37f, 0.36f, 0.3f}, swMesh, glm::angleAxis(0.38f, glm::vec3(1, 0, 0)));

    if (auto r = writeGltf(m, argv[1]); !r) {
        std::fprintf(stderr, "generate_car: %s\n", r.error().c_str());
        return 1;
    }
    std::printf("generate_car: wrote %s (%zu triangles, %zu nodes)\n", argv[1], m.triangleCount(), m.nodes.size());
    return 0;
}
