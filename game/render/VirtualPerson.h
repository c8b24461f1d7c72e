#pragma once
// VirtualPerson: the paper's "virtual person", a simple 3D figure whose head and hands mirror the
// tracked pose (AvatarPose), so that the player sees at a glance what the tracker makes of them.
//
// It stands beside the road, about 1.8 m tall, facing the camera, and is posed like a mirror image
// of the camera picture: a hand on the image's right is the hand on the screen's right, a raised hand
// rises. Head: an ellipsoid with eyes, rolled by the face roll; hands: spheres, red for the right
// hand and blue for the left (the tracker overlay's colours), smaller when a fist, grey and hanging
// at the side when lost.
//
// The pose maths (avatarSkeleton, avatarRoot) is pure and unit-tested; the drawing is a handful of
// unit shapes (sphere, rod, block) uploaded once and placed per part as Renderer draw items.

#include <expected>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "render/AvatarPose.h"
#include "render/GpuModel.h"
#include "render/Renderer.h"

namespace hd {

struct VirtualPersonSettings {
    float metresPerFaceRadius = 0.1f;  ///< body units to metres (a face radius is about 10 cm)
    /// Where the figure stands in the car's frame (+X the car's left, +Y up, +Z forward), metres,
    /// at the height of the car's tyres. Chase and orbit cameras: 2.4 m right of the car, 1 m ahead.
    glm::vec3 besideCarM{-2.4f, 0.0f, 1.0f};
    /// Cockpit camera: further ahead on the right, where the windscreen shows it.
    glm::vec3 aheadOfCockpitM{-2.2f, 0.0f, 8.0f};
};

/// The figure's joints in its own frame: metres, origin on the ground between the feet, +X to the
/// viewer's right (the image's right), +Y up, +Z towards the viewer.
struct AvatarSkeleton {
    struct Arm {
        glm::vec3 shoulder{0.0f};
        glm::vec3 elbow{0.0f};
        glm::vec3 hand{0.0f};
        bool visible = false;
        bool fist = false;
    };
    glm::vec3 head{0.0f};      ///< centre of the head
    float headRollRad = 0.0f;  ///< about +Z: + = counter-clockwise as the viewer sees it
    Arm right, left;           ///< the person's right and left arms
};

/// Fixed proportions of the 1.8 m figure, metres (its frame as in AvatarSkeleton).
struct AvatarBody {
    static constexpr float kHeadCentreY = 1.64f;  ///< where the body reference (face centre) sits
    static constexpr float kShoulderY = 1.43f;
    static constexpr float kShoulderHalfWidth = 0.21f;
    static constexpr float kUpperArm = 0.30f;
    static constexpr float kForearm = 0.28f;
    static constexpr float kMaxHandForward = 0.3f;       ///< hands come forward (towards the viewer) up to this
    static constexpr float kMaxOffsetFaceRadii = 12.0f;  ///< pose positions are clamped to +-this
};

/// Joints for `pose`. Non-finite inputs count as lost (hands) or as zero (face offset, roll). A hand
/// within reach is reached with the elbow bent down and out; one beyond reach stretches the arm so
/// that the hand is still drawn where the tracker put it.
AvatarSkeleton avatarSkeleton(const AvatarPose& pose, const VirtualPersonSettings& settings = {});

/// Figure-to-world transform: standing at `placementInCar` (car frame, see VirtualPersonSettings)
/// on the ground `groundBelowOriginM` below the car's origin, turned about +Y to face `eye`.
/// Uses the car's yaw only, so the figure stays upright when the car rolls or pitches.
glm::mat4 avatarRoot(glm::vec3 carPosition, float carYawRad, glm::vec3 placementInCar, float groundBelowOriginM,
                     glm::vec3 eye);

class VirtualPerson {
public:
    /// Uploads the shapes. Needs the GL context current; one line on failure.
    static std::expected<std::unique_ptr<VirtualPerson>, std::string> create(
        const VirtualPersonSettings& settings = {});
    ~VirtualPerson();
    VirtualPerson(const VirtualPerson&) = delete;
    VirtualPerson& operator=(const VirtualPerson&) = delete;

    /// Appends one draw item per body part for `pose`, the figure placed by `root` (avatarRoot).
    /// The items point into this object: draw them before the next call.
    void appendItems(const AvatarPose& pose, const glm::mat4& root, std::vector<DrawItem>& items) const;

    const VirtualPersonSettings& settings() const { return settings_; }

private:
    VirtualPerson() = default;
    VirtualPersonSettings settings_;
    std::unique_ptr<GpuModel> head_, shirtBall_, rightHand_, leftHand_, lostHand_;
    std::unique_ptr<GpuModel> shirtRod_, skinRod_, legRod_, shirtBlock_, shoeBlock_;
};

}  // namespace hd
