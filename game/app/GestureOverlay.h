#pragma once
// GestureOverlay: what the gesture module made of the camera picture, drawn onto it for the
// picture-in-picture (issue 8): the tracker's parts, rings and chains (TrackerOverlay), the steering
// wheel (hub, rim and a spoke at the current wheel angle), the four pedal-zone bands around the pedal
// hand's column (F, N, B, R, the current one lit) and "right/left hand missing" when a failsafe is on.

#include <opencv2/core/mat.hpp>

#include "gesture/GestureView.h"
#include "tracker/MotionFrame.h"

namespace hd {

/// Draws onto an 8-bit BGR image in place (anything else is left alone). Without a body reference
/// (view.hasBody false) only the tracker's parts and a "no body reference" note are drawn.
///
/// The spoke shows where the steering hand belongs at view.wheelAngleRad: turning right moves it
/// down the rim from view.restAngleRad, so it turns clockwise in the picture when the hand rests on
/// the image's right (a mirrored camera) and anticlockwise when it rests on the left (unmirrored).
void drawGestureOverlay(cv::Mat& bgr, const MotionFrame& motion, const GestureView& view);

}  // namespace hd
