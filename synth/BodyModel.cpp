#include "synth/BodyModel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

namespace hd::synth {

namespace {

cv::Point2d normalised(cv::Point2d v) {
    const double n = std::hypot(v.x, v.y);
    return n > 1e-12 ? v * (1.0 / n) : cv::Point2d(0.0, -1.0);
}

cv::Point2d placeElbow(const BodyLayout& body, int side, cv::Point2d shoulder, cv::Point2d wrist) {
    const double outward = side == kRight ? -1.0 : 1.0;  // the right arm is on the image's left
    const cv::Point2d towardsHand = normalised(wrist - shoulder);
    const cv::Point2d hang = normalised(cv::Point2d(0.35 * outward, 1.0) + towardsHand * 0.6);
    cv::Point2d elbow = shoulder + hang * body.upperArm;
    const cv::Point2d ew = wrist - elbow;
    const double len = std::hypot(ew.x, ew.y);
    if (len > body.forearm) elbow = wrist - ew * (body.forearm / len);
    if (body.armReach > 0.0) {
        // A straight arm pointing at the camera: both segments foreshortened alike, so the elbow
        // divides shoulder-wrist in the ratio of the two lengths.
        const cv::Point2d straight = shoulder + (wrist - shoulder) * (body.upperArm / (body.upperArm + body.forearm));
        elbow += (straight - elbow) * std::min(1.0, body.armReach);
    }
    return elbow;
}

}  // namespace

ArmPose poseArm(const BodyLayout& body, int side, cv::Point2d palm, double handScale) {
    ArmPose arm;
    arm.shoulder = body.shoulder(side);
    arm.palm = palm;
    const double offset = body.wristToPalm * handScale;
    // The wrist depends on the forearm direction, which depends on the elbow: two fixed-point
    // passes converge well within a pixel for these proportions.
    cv::Point2d dir = normalised(palm - arm.shoulder);
    for (int pass = 0; pass < 2; ++pass) {
        arm.wrist = palm - dir * offset;
        arm.elbow = placeElbow(body, side, arm.shoulder, arm.wrist);
        dir = normalised(palm - arm.elbow);
    }
    arm.wrist = palm - dir * offset;
    // Hands are held a little more upright than the forearm (gripping a wheel).
    arm.handDir = normalised(dir * 0.65 + cv::Point2d(0.0, -1.0) * 0.35);
    return arm;
}

BodyLayout variedBody(std::uint64_t seed) {
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ull + 5u);
    BodyLayout b;
    const double face = rng.uniform(0.92, 1.08), hand = rng.uniform(0.92, 1.08), build = rng.uniform(0.92, 1.08);
    b.faceAxes *= face;
    b.faceCentre.y = b.neckPivot.y - (BodyLayout{}.neckPivot.y - BodyLayout{}.faceCentre.y) * face;
    b.palmAcross *= hand;
    b.palmAlong *= hand;
    b.wristToPalm *= hand;
    b.shoulderX *= build;
    b.upperArm *= build;
    b.forearm *= build;
    b.sleeveHalfWidth *= build;
    b.elbowHalfWidth *= build;
    b.wristHalfWidth *= build;
    b.offsetX = rng.uniform(-0.05, 0.05);
    return b;
}

double pedalHandY(const BodyLayout& body, int zone, double depth) {
    const auto& y = body.pedalY;
    const double b0 = 0.5 * (y[0] + y[1]), b1 = 0.5 * (y[1] + y[2]), b2 = 0.5 * (y[2] + y[3]);
    depth = std::clamp(depth, 0.0, 1.0);
    switch (zone) {
        case 0: return b0 - depth * (b0 - y[0]);
        case 2: return b1 + depth * (b2 - b1);
        case 3: return y[3];
        default: return y[1];
    }
}

cv::Point2d steeringPalm(const BodyLayout& body, double angleDeg) {
    const double a = angleDeg * std::numbers::pi / 180.0;
    return body.wheelCentre + cv::Point2d(-std::cos(a), std::sin(a)) * body.wheelRadius;
}

}  // namespace hd::synth
