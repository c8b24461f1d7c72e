#include "render/VirtualPerson.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/MeshBuilder.h"

namespace hd {

// ---------------------------------------------------------------------------------------------
// Pose maths
// ---------------------------------------------------------------------------------------------
namespace {

float clampedOrZero(float v, float limit) { return std::isfinite(v) ? std::clamp(v, -limit, limit) : 0.0f; }

/// Two-bone reach (shoulder -> elbow -> hand), the elbow in the plane of the arm and a pole that
/// points down, outwards and back, which is where a relaxed elbow sits.
glm::vec3 elbowFor(glm::vec3 shoulder, glm::vec3 hand, float upper, float fore, float side) {
    const glm::vec3 d = hand - shoulder;
    float len = glm::length(d);
    const glm::vec3 dir = len > 1e-4f ? d / len : glm::vec3(0.0f, -1.0f, 0.0f);
    if (len >= upper + fore) return shoulder + dir * (len * upper / (upper + fore));  // stretched straight
    len = std::max(len, std::abs(upper - fore) + 1e-3f);
    // Law of cosines: distance along the arm to the foot of the elbow's perpendicular, and its height.
    const float along = (upper * upper - fore * fore + len * len) / (2.0f * len);
    const float height = std::sqrt(std::max(0.0f, upper * upper - along * along));
    const glm::vec3 pole = glm::normalize(glm::vec3(0.5f * side, -1.0f, -0.3f));
    glm::vec3 perp = pole - glm::dot(pole, dir) * dir;
    if (glm::length(perp) < 1e-4f) perp = glm::vec3(side, 0.0f, 0.0f) - dir.x * side * dir;  // arm along the pole
    return shoulder + dir * along + glm::normalize(perp) * height;
}

void poseArm(AvatarSkeleton::Arm& arm, const AvatarHand& hand, float side, float metres) {
    using B = AvatarBody;
    arm.shoulder = glm::vec3(side * B::kShoulderHalfWidth, B::kShoulderY, 0.0f);
    arm.visible = hand.visible && std::isfinite(hand.x) && std::isfinite(hand.y);
    arm.fist = hand.fist;
    const float reach = B::kUpperArm + B::kForearm;
    if (arm.visible) {
        arm.hand = glm::vec3(
            std::clamp(hand.x, -B::kMaxOffsetFaceRadii, B::kMaxOffsetFaceRadii) * metres,
            B::kHeadCentreY - std::clamp(hand.y, -B::kMaxOffsetFaceRadii, B::kMaxOffsetFaceRadii) * metres, 0.0f);
        // The picture has no depth: a hand that looks close to its shoulder is in front of the body
        // (on the wheel), so bring it forward as far as 90 % of the arm's reach allows.
        const float inPlane = glm::length(glm::vec2(arm.hand - arm.shoulder));
        const float reachLeft = 0.9f * reach;
        arm.hand.z = std::min(B::kMaxHandForward, std::sqrt(std::max(0.0f, reachLeft * reachLeft - inPlane * inPlane)));
    } else {
        arm.hand = arm.shoulder + glm::vec3(0.08f * side, -0.97f * reach, 0.04f);  // hanging at the side
    }
    arm.elbow = elbowFor(arm.shoulder, arm.hand, B::kUpperArm, B::kForearm, side);
}

}  // namespace

AvatarSkeleton avatarSkeleton(const AvatarPose& pose, const VirtualPersonSettings& settings) {
    const float metres = std::isfinite(settings.metresPerFaceRadius) && settings.metresPerFaceRadius > 0.0f
                             ? settings.metresPerFaceRadius
                             : VirtualPersonSettings{}.metresPerFaceRadius;
    AvatarSkeleton k;
    // A lean of more than a few face radii is a tracking error, not a posture.
    k.head = glm::vec3(clampedOrZero(pose.faceX, 4.0f) * metres,
                       AvatarBody::kHeadCentreY - clampedOrZero(pose.faceY, 4.0f) * metres, 0.0f);
    k.headRollRad = std::isfinite(pose.faceRollRad) ? std::remainder(pose.faceRollRad, glm::two_pi<float>()) : 0.0f;
    // Unmirrored camera: the person faces it, so their right shoulder is on the image's left (-X).
    const float rightSide = pose.mirrored ? 1.0f : -1.0f;
    poseArm(k.right, pose.right, rightSide, metres);
    poseArm(k.left, pose.left, -rightSide, metres);
    return k;
}

glm::mat4 avatarRoot(glm::vec3 carPosition, float carYawRad, glm::vec3 placementInCar, float groundBelowOriginM,
                     glm::vec3 eye) {
    const glm::quat yaw = glm::angleAxis(std::isfinite(carYawRad) ? carYawRad : 0.0f, glm::vec3(0.0f, 1.0f, 0.0f));
    glm::vec3 pos = carPosition + yaw * glm::vec3(placementInCar.x, 0.0f, placementInCar.z);
    pos.y += placementInCar.y - groundBelowOriginM;
    // Turn the figure's +Z (its front) towards the eye, about the vertical only.
    const float dx = eye.x - pos.x, dz = eye.z - pos.z;
    const float facing = dx * dx + dz * dz > 1e-8f ? std::atan2(dx, dz) : carYawRad + glm::pi<float>();
    return glm::rotate(glm::translate(glm::mat4(1.0f), pos), facing, glm::vec3(0.0f, 1.0f, 0.0f));
}

// ---------------------------------------------------------------------------------------------
// Shapes: unit sphere (radius 1), rod (along X, length 1, radius 1), block (half extents 1)
// ---------------------------------------------------------------------------------------------
namespace {

void addSphere(MeshPrimitive& prim, const glm::mat4& xf, int rings = 14, int segments = 20) {
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= rings; ++i) {
        const float a = glm::pi<float>() * static_cast<float>(i) / static_cast<float>(rings);
        profile.emplace_back(-std::cos(a), std::sin(a));
    }
    addLathe(prim, xf, profile, segments);
}

glm::mat4 ball(glm::vec3 centre, glm::vec3 radii) { return glm::scale(glm::translate(glm::mat4(1.0f), centre), radii); }

/// Maps the unit rod (X from -0.5 to 0.5, radius 1) onto the segment a..b with radius r.
glm::mat4 rodBetween(glm::vec3 a, glm::vec3 b, float r) {
    const glm::vec3 d = b - a;
    const float len = std::max(glm::length(d), 1e-4f);
    const glm::vec3 x = d / len;
    const glm::vec3 ref = std::abs(x.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec3 z = glm::normalize(glm::cross(x, ref));
    const glm::vec3 y = glm::cross(z, x);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(x * len, 0.0f);
    m[1] = glm::vec4(y * r, 0.0f);
    m[2] = glm::vec4(z * r, 0.0f);
    m[3] = glm::vec4(0.5f * (a + b), 1.0f);
    return m;
}

std::expected<std::unique_ptr<GpuModel>, std::string> uploadShape(const char* name, glm::vec3 colour,
                                                                  glm::vec3 emissive, void (*build)(MeshPrimitive&)) {
    ModelData m;
    MeshPrimitive p;
    p.material = addMaterial(m, name, glm::vec4(colour, 1.0f), 0.0f, 0.6f, emissive);
    build(p);
    Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(p));
    m.meshes.push_back(std::move(mesh));
    addNode(m, name, -1, glm::vec3(0.0f), 0);
    return GpuModel::upload(m);
}

void buildSphere(MeshPrimitive& p) { addSphere(p, glm::mat4(1.0f)); }
void buildRod(MeshPrimitive& p) { addCylinderX(p, glm::mat4(1.0f), 1.0f, 0.5f, 16); }
void buildBlock(MeshPrimitive& p) { addBox(p, glm::mat4(1.0f), glm::vec3(1.0f)); }

/// Unit head (radius 1, facing +Z): skin with a nose, dark eyes and mouth, and a hair cap, so that
/// which way it faces and how far it rolls read at a glance.
std::expected<std::unique_ptr<GpuModel>, std::string> uploadHead(glm::vec3 skin) {
    ModelData m;
    MeshPrimitive face, dark, hair;
    face.material = addMaterial(m, "skin", glm::vec4(skin, 1.0f), 0.0f, 0.7f);
    dark.material = addMaterial(m, "eyes", glm::vec4(0.01f, 0.01f, 0.01f, 1.0f), 0.0f, 0.3f);
    hair.material = addMaterial(m, "hair", glm::vec4(0.06f, 0.03f, 0.015f, 1.0f), 0.0f, 0.9f);
    addSphere(face, glm::mat4(1.0f), 16, 24);
    addSphere(face, ball({0.0f, -0.08f, 0.98f}, glm::vec3(0.13f)));
    for (float side : {-1.0f, 1.0f}) addSphere(dark, ball({0.37f * side, 0.22f, 0.87f}, {0.15f, 0.15f, 0.1f}));
    addSphere(dark, ball({0.0f, -0.45f, 0.87f}, {0.3f, 0.06f, 0.08f}));
    // Cap: the upper part of a slightly larger sphere, its axis tilted back so the forehead shows.
    std::vector<glm::vec2> cap;
    for (int i = 0; i <= 8; ++i) {
        const float a = 1.2f * static_cast<float>(i) / 8.0f;  // from the crown down to ~69 deg
        cap.emplace_back(1.08f * std::cos(a), 1.08f * std::sin(a));
    }
    std::reverse(cap.begin(), cap.end());  // x increasing: faces outwards
    const glm::mat4 upBack = glm::rotate(glm::rotate(glm::mat4(1.0f), -0.45f, glm::vec3(1, 0, 0)),
                                         glm::half_pi<float>(), glm::vec3(0, 0, 1));
    addLathe(hair, upBack, cap, 24);
    Mesh mesh;
    mesh.name = "head";
    mesh.primitives = {std::move(face), std::move(dark), std::move(hair)};
    m.meshes.push_back(std::move(mesh));
    addNode(m, "head", -1, glm::vec3(0.0f), 0);
    return GpuModel::upload(m);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// VirtualPerson
// ---------------------------------------------------------------------------------------------
std::expected<std::unique_ptr<VirtualPerson>, std::string> VirtualPerson::create(
    const VirtualPersonSettings& settings) {
    std::unique_ptr<VirtualPerson> v(new VirtualPerson());
    v->settings_ = settings;
    // Linear colours (the scene shader applies gamma): warm skin, a yellow shirt that stands out on
    // grass and sky, navy trousers; hands in the tracker overlay's colours, slightly emissive so
    // they read in the figure's own shadow.
    const glm::vec3 skin(0.62f, 0.34f, 0.2f), shirt(0.85f, 0.55f, 0.04f), trousers(0.03f, 0.04f, 0.12f);
    struct Job {
        std::unique_ptr<GpuModel>* out;
        const char* name;
        glm::vec3 colour, emissive;
        void (*build)(MeshPrimitive&);
    };
    const Job jobs[] = {
        {&v->shirtBall_, "shirt_ball", shirt, glm::vec3(0.0f), buildSphere},
        {&v->rightHand_, "right_hand", {0.9f, 0.04f, 0.03f}, {0.25f, 0.01f, 0.0f}, buildSphere},
        {&v->leftHand_, "left_hand", {0.04f, 0.25f, 0.95f}, {0.0f, 0.05f, 0.25f}, buildSphere},
        {&v->lostHand_, "lost_hand", {0.22f, 0.22f, 0.22f}, glm::vec3(0.0f), buildSphere},
        {&v->shirtRod_, "sleeve", shirt, glm::vec3(0.0f), buildRod},
        {&v->skinRod_, "forearm", skin, glm::vec3(0.0f), buildRod},
        {&v->legRod_, "leg", trousers, glm::vec3(0.0f), buildRod},
        {&v->shirtBlock_, "torso", shirt, glm::vec3(0.0f), buildBlock},
        {&v->shoeBlock_, "shoe", {0.02f, 0.02f, 0.02f}, glm::vec3(0.0f), buildBlock},
    };
    for (const Job& j : jobs) {
        auto m = uploadShape(j.name, j.colour, j.emissive, j.build);
        if (!m) return std::unexpected("virtual person: " + m.error());
        *j.out = std::move(*m);
    }
    auto head = uploadHead(skin);
    if (!head) return std::unexpected("virtual person: " + head.error());
    v->head_ = std::move(*head);
    return v;
}

VirtualPerson::~VirtualPerson() = default;

void VirtualPerson::appendItems(const AvatarPose& pose, const glm::mat4& root, std::vector<DrawItem>& items) const {
    const AvatarSkeleton k = avatarSkeleton(pose, settings_);
    auto add = [&](const GpuModel* model, const glm::mat4& local) {
        items.push_back({model, root * local, nullptr, true});
    };
    using B = AvatarBody;
    // Legs, shoes, torso: fixed.
    for (float side : {-1.0f, 1.0f}) {
        add(legRod_.get(), rodBetween({0.1f * side, 0.95f, 0.0f}, {0.12f * side, 0.08f, 0.0f}, 0.075f));
        add(shoeBlock_.get(), ball({0.12f * side, 0.045f, 0.05f}, {0.065f, 0.045f, 0.13f}));
    }
    const float torsoTop = B::kShoulderY + 0.02f;
    add(shirtBlock_.get(), ball({0.0f, 0.5f * (torsoTop + 0.9f), 0.0f}, {0.19f, 0.5f * (torsoTop - 0.9f), 0.11f}));
    // Neck from the torso to the head, wherever the head leans.
    add(skinRod_.get(), rodBetween({0.0f, torsoTop - 0.04f, 0.0f}, k.head - glm::vec3(0.0f, 0.08f, 0.0f), 0.05f));
    const glm::mat4 head =
        glm::rotate(glm::translate(glm::mat4(1.0f), k.head), k.headRollRad, glm::vec3(0.0f, 0.0f, 1.0f));
    add(head_.get(), glm::scale(head, {0.095f, 0.12f, 0.105f}));
    for (const AvatarSkeleton::Arm* arm : {&k.right, &k.left}) {
        add(shirtBall_.get(), ball(arm->shoulder, glm::vec3(0.075f)));
        add(shirtRod_.get(), rodBetween(arm->shoulder, arm->elbow, 0.058f));
        add(shirtBall_.get(), ball(arm->elbow, glm::vec3(0.058f)));
        add(skinRod_.get(), rodBetween(arm->elbow, arm->hand, 0.045f));
        const GpuModel* hand = !arm->visible ? lostHand_.get() : arm == &k.right ? rightHand_.get() : leftHand_.get();
        add(hand, ball(arm->hand, glm::vec3(arm->fist && arm->visible ? 0.065f : 0.095f)));
    }
}

}  // namespace hd
