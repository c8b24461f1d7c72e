#pragma once
// BodyFrame: image pixels to body units and back. Every gesture length is measured in face radii
// from the face centre, so the same gesture gives the same controls whether the person sits near
// the camera or twice as far away, and the person's own right is the same side whether or not the
// camera image is mirrored.
//
// Body units: x towards the person's own right hand, y down (image rows), both in face radii,
// origin at the face centre.

namespace hd {

struct BodyPoint {
    float x = 0.0f;  ///< face radii towards the person's right
    float y = 0.0f;  ///< face radii downwards
    bool operator==(const BodyPoint&) const = default;
};

struct BodyFrame {
    float faceX = 0.0f;       ///< face centre, image pixels
    float faceY = 0.0f;
    float faceRadiusPx = 1.0f;///< the unit, pixels (> 0)
    bool mirrored = false;    ///< selfie view: the person's right hand is on the image's right

    /// Image pixels to body units.
    BodyPoint toBody(float xPx, float yPx) const {
        const float side = mirrored ? 1.0f : -1.0f;
        return {side * (xPx - faceX) / faceRadiusPx, (yPx - faceY) / faceRadiusPx};
    }
    /// Body units to image pixels: {x, y}.
    BodyPoint toImage(BodyPoint b) const {
        const float side = mirrored ? 1.0f : -1.0f;
        return {faceX + side * b.x * faceRadiusPx, faceY + b.y * faceRadiusPx};
    }
};

}  // namespace hd
