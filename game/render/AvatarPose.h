#pragma once
// AvatarPose: what the "virtual person" (VirtualPerson.h) mirrors, in body units so that the renderer
// needs no tracker types: positions are relative to the body reference (the smoothed face centre),
// measured in face radii, x towards the image's right, y down, as in the camera image.

namespace hd {

struct AvatarHand {
    float x = 0.0f;        ///< face radii right of the body reference (image x)
    float y = 0.0f;        ///< face radii below the body reference (image y)
    bool visible = false;  ///< tracked or predicted; false = lost: the arm hangs at the side, greyed
    bool fist = false;     ///< closed hand: drawn smaller
};

struct AvatarPose {
    float faceX = 0.0f;  ///< current face centre relative to the body reference, face radii (a lean)
    float faceY = 0.0f;
    float faceRollRad = 0.0f;  ///< in-plane head rotation, + = counter-clockwise in the image
    AvatarHand right;          ///< the person's own right hand
    AvatarHand left;           ///< the person's own left hand
    /// The camera image is mirrored (selfie view): the person's right side is on the image's right.
    /// Default false, as the tracker's default: the right shoulder is on the image's left. Only
    /// decides which shoulder each arm hangs from; the hands go where x, y say either way.
    bool mirrored = false;
};

}  // namespace hd
