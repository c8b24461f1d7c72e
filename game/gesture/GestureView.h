#pragma once
// GestureView: what the gesture module made of the last motion frame, in the camera image's own
// pixels, for drawing (the picture-in-picture overlay, the HUD) and nothing else. Plain data.

#include <array>

#include "sim/Controls.h"

namespace hd {

struct GestureView {
    bool hasBody = false;          ///< a face reference exists (else nothing below is meaningful)
    float faceX = 0.0f;            ///< the body reference: smoothed face centre, image pixels
    float faceY = 0.0f;
    float faceRadiusPx = 0.0f;     ///< smoothed face radius, pixels: the unit of every gesture length

    float hubX = 0.0f;             ///< steering-wheel hub, image pixels (origin top-left, y down)
    float hubY = 0.0f;
    float wheelRadiusPx = 0.0f;    ///< rim radius, pixels
    float restAngleRad = 0.0f;     ///< image angle of the right hand at rest (atan2 in image axes: x right, y down)
    float wheelAngleRad = 0.0f;    ///< current wheel angle, + = turning right (as the driver sees it)
    float steer = 0.0f;            ///< -1 full left .. +1 full right, as sent to the simulation

    /// Pedal bands: image rows (pixels) of the three borders between the four zones, top to bottom:
    /// Forward | Neutral, Neutral | Brake, Brake | Reverse. The bands are drawn around bandX.
    std::array<float, 3> zoneBorderYPx{};
    float bandX = 0.0f;            ///< image column the pedal hand rests at, pixels
    float bandHalfWidthPx = 0.0f;
    PedalZone zone = PedalZone::None;  ///< the zone picked (None: no pedal hand yet)
    float pedalDepth = 0.0f;       ///< 0..1 depth into Forward or Brake

    bool rightMissing = false;     ///< the steering hand is lost or occluded (failsafe active)
    bool leftMissing = false;      ///< the pedal hand is lost or occluded (failsafe active)
};

}  // namespace hd
