#pragma once
// BodyModel: the proportions and the arm kinematics of the synthetic driver.
//
// "Body units" are fractions of the frame height at depth scale 1, measured in the image: x from
// the body's midline (positive = towards the image's right), y from the top of the frame
// (positive = down). The camera is not mirrored, so the person's own right arm (side 0) is on the
// image's left (negative x).

#include <array>
#include <cstdint>

#include <opencv2/core/types.hpp>

namespace hd::synth {

/// Arm/hand index: 0 = the person's right, 1 = the person's left (same order as PartId).
inline constexpr int kRight = 0;
inline constexpr int kLeft = 1;

/// Proportions, body units. Chosen to look like a webcam at ~70 cm from a seated driver.
struct BodyLayout {
    cv::Point2d faceCentre{0.0, 0.29};   ///< face ellipse centre at roll 0
    cv::Point2d faceAxes{0.082, 0.106};  ///< face semi-axes (x, y)
    cv::Point2d neckPivot{0.0, 0.44};    ///< the head rolls about this point
    double shoulderX = 0.19;             ///< |x| of the shoulder joints
    double shoulderY = 0.51;             ///< y of the shoulder joints
    double upperArm = 0.28;              ///< shoulder to elbow as seen in the image (the upper arm hangs down)
    double forearm = 0.36;               ///< longest elbow-to-wrist distance in the image (forearms point
                                         ///< towards the camera and look shorter most of the time)
    double sleeveHalfWidth = 0.048;      ///< upper arm (in clothing), at the shoulder
    double elbowHalfWidth = 0.034;       ///< bare forearm at the elbow
    double wristHalfWidth = 0.024;       ///< bare forearm at the wrist
    double palmAcross = 0.039;           ///< palm semi-axis across the hand
    double palmAlong = 0.044;            ///< palm semi-axis along the hand (wrist to fingers)
    /// The hand's ground-truth radius: mean of the palm's semi-axes.
    double palmRadius() const { return 0.5 * (palmAcross + palmAlong); }
    double wristToPalm = 0.037;          ///< wrist joint to palm centre along the hand
    cv::Point2d wheelCentre{0.0, 0.74};  ///< the (invisible) steering wheel, in front of the chest
    double wheelRadius = 0.16;
    cv::Point2d leftRest{0.30, 0.74};    ///< the pedal hand's neutral position
    /// Pedal-hand heights (y) for the four zones: raised, neutral, brake, lowered.
    std::array<double, 4> pedalY{0.56, 0.73, 0.84, 0.93};
    double scalePivotY = 0.62;           ///< depth scaling is about (0, scalePivotY)
    double offsetX = 0.0;                ///< where the body's midline sits, body units right of the image centre
    /// Arms stretched towards the camera, 0..1 (a driver sitting back from a far wheel): 0 = the
    /// upper arm hangs and only the forearm points forward; 1 = shoulder, elbow and wrist in one
    /// line (the upper arm foreshortened as much as the forearm) and the hands nearer the camera,
    /// larger by reachHandGrowth.
    double armReach = 0.0;
    static constexpr double reachHandGrowth = 0.3;
    /// Shoulder joint of arm `side` (kRight on the image's left).
    cv::Point2d shoulder(int side) const { return {side == kRight ? -shoulderX : shoulderX, shoulderY}; }
};

/// A person of slightly different build, sitting slightly off-centre, drawn from `seed`: face,
/// hands, shoulders and arms each scaled by 0.92..1.08, midline shifted by up to +-0.05.
BodyLayout variedBody(std::uint64_t seed);

/// The posed arm of one side, body units (already including the hand-size factor of the pose).
struct ArmPose {
    cv::Point2d shoulder;
    cv::Point2d elbow;
    cv::Point2d wrist;
    cv::Point2d palm;     ///< palm centre (the ground-truth point)
    cv::Point2d handDir;  ///< unit vector from the wrist towards the fingers
};

/// Poses one arm so that its palm centre lands on `palm`. A frontal camera sees the forearm
/// foreshortened (it points forward to the wheel), so this is not 2-D inverse kinematics with
/// fixed lengths: the upper arm hangs down and a little outwards, swung towards the hand, and the
/// elbow is pulled towards the hand only when the forearm would look longer than `forearm`.
/// The palm always stays where asked (the ground truth is the drawn palm).
ArmPose poseArm(const BodyLayout& body, int side, cv::Point2d palm, double handScale);

/// Height (y, body units) of the pedal hand for zone `zone` (0 raised = forward, 1 neutral,
/// 2 brake, 3 lowered = reverse) and a depth 0..1 into the forward or brake zone: this person's
/// zone borders lie midway between their pedalY heights; full throttle is their raised height,
/// full brake the brake|reverse border. Neutral and reverse ignore the depth.
double pedalHandY(const BodyLayout& body, int zone, double depth);

/// Position of the right-hand palm at steering-wheel angle `angleDeg` (0 = hands at 9 and 3
/// o'clock, + = the driver turns right: the right hand, on the image's left, moves down).
cv::Point2d steeringPalm(const BodyLayout& body, double angleDeg);

}  // namespace hd::synth
