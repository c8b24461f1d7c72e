#pragma once
// DrawnScene: simple hand-drawn test frames for the tracker (a face-like ellipse with eyes,
// a torso, sleeves, skin forearms and hands on a plain background). Independent of the synthetic
// generator so that the tracker's own tests need nothing else.

#include <opencv2/core.hpp>

#include "tracker/MotionFrame.h"

namespace hd::test {

struct DrawnArm {
    cv::Point2f palm;        ///< palm centre, pixels (ground truth)
    cv::Point2f elbow;       ///< where the sleeve ends (the direction of the forearm, see forearmLength)
    HandShape shape = HandShape::Fist;
    bool visible = true;
};

struct DrawnScene {
    cv::Size size{320, 240};
    cv::Point2f face{160, 65};
    float faceRadius = 20;   ///< sqrt(a * b) of the face ellipse, pixels
    float rollDeg = 0;       ///< + = counter-clockwise in the image
    bool faceVisible = true;
    DrawnArm right{{110, 170}, {70, 225}};  ///< person's right: image left (unmirrored)
    DrawnArm left{{210, 170}, {250, 225}};
    float palmRadius = 9;
    float forearmLength = 60;               ///< palm to elbow, pixels; <= 0: use the elbow as given
    cv::Scalar skin{120, 150, 205};         ///< BGR
    cv::Scalar background{90, 110, 60};
    bool leftInFront = true;                ///< draw order when arms cross
};

/// Scales every length of the scene by `k` (frame size included).
DrawnScene scaled(DrawnScene s, float k);

cv::Mat drawScene(const DrawnScene& s);

}  // namespace hd::test
