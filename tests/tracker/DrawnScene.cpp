#include "DrawnScene.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hd::test {

namespace {

cv::Point ip(cv::Point2f p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

void drawArm(cv::Mat& img, const DrawnScene& s, DrawnArm a) {
    if (!a.visible) return;
    if (s.forearmLength > 0) {
        const cv::Point2f e = a.elbow - a.palm;
        const float n = std::hypot(e.x, e.y);
        if (n > 0) a.elbow = a.palm + e * (s.forearmLength / n);
    }
    const cv::Point2f d = a.palm - a.elbow;
    const float len = std::hypot(d.x, d.y);
    const cv::Point2f u = len > 0 ? d / len : cv::Point2f(0, -1);
    const cv::Point2f n(-u.y, u.x);
    const float r = s.palmRadius;
    const cv::Point2f wrist = a.palm - u * (0.9f * r);
    // Forearm: a tapered skin quad from the elbow to the wrist.
    std::vector<cv::Point> quad = {ip(a.elbow + n * (0.75f * r)), ip(wrist + n * (0.55f * r)), ip(wrist - n * (0.55f * r)),
                                   ip(a.elbow - n * (0.75f * r))};
    cv::fillConvexPoly(img, quad, s.skin, cv::LINE_AA);
    // Sleeve from the elbow outwards (down and out of the frame).
    const cv::Point2f sleeveEnd = a.elbow - u * (6 * r);
    cv::line(img, ip(a.elbow - u * (0.5f * r)), ip(sleeveEnd), cv::Scalar(40, 40, 140), static_cast<int>(2.4f * r), cv::LINE_AA);
    if (a.shape == HandShape::Open) {
        cv::ellipse(img, ip(a.palm), cv::Size(static_cast<int>(0.95f * r), static_cast<int>(r)),
                    std::atan2(u.y, u.x) * 180.0 / CV_PI, 0, 360, s.skin, cv::FILLED, cv::LINE_AA);
        const float fan[5] = {-70, -35, -10, 15, 40};
        const float lens[5] = {1.3f, 2.0f, 2.2f, 2.0f, 1.7f};
        for (int i = 0; i < 5; ++i) {
            const float ang = std::atan2(u.y, u.x) + fan[i] * static_cast<float>(CV_PI) / 180.0f;
            const cv::Point2f tip = a.palm + cv::Point2f(std::cos(ang), std::sin(ang)) * (r * lens[i]);
            cv::line(img, ip(a.palm), ip(tip), s.skin, std::max(1, static_cast<int>(0.38f * r)), cv::LINE_AA);
        }
    } else {
        cv::circle(img, ip(a.palm), static_cast<int>(r), s.skin, cv::FILLED, cv::LINE_AA);
    }
    // A faint outline, as a real hand has against other skin.
    cv::circle(img, ip(a.palm), static_cast<int>(r), s.skin * 0.8, 1, cv::LINE_AA);
}

}  // namespace

DrawnScene scaled(DrawnScene s, float k) {
    s.size = cv::Size(static_cast<int>(std::lround(static_cast<float>(s.size.width) * k)),
                      static_cast<int>(std::lround(static_cast<float>(s.size.height) * k)));
    s.face *= k;
    s.faceRadius *= k;
    for (DrawnArm* a : {&s.right, &s.left}) {
        a->palm *= k;
        a->elbow *= k;
    }
    s.palmRadius *= k;
    s.forearmLength *= k;
    return s;
}

cv::Mat drawScene(const DrawnScene& s) {
    cv::Mat img(s.size, CV_8UC3, s.background);
    const float a = s.faceRadius * 0.87f, b = s.faceRadius * 1.15f;
    // Torso (shirt) below the face.
    cv::rectangle(img, ip(s.face + cv::Point2f(-3.2f * s.faceRadius, 2.3f * s.faceRadius)),
                  ip(s.face + cv::Point2f(3.2f * s.faceRadius, 12 * s.faceRadius)), cv::Scalar(130, 60, 50), cv::FILLED);
    if (s.faceVisible) {
        // Neck, then the face ellipse turned by the roll (cv::ellipse angles are clockwise on screen).
        cv::rectangle(img, ip(s.face + cv::Point2f(-0.4f * s.faceRadius, 0.5f * s.faceRadius)),
                      ip(s.face + cv::Point2f(0.4f * s.faceRadius, 2.4f * s.faceRadius)), s.skin * 0.92, cv::FILLED);
        cv::ellipse(img, ip(s.face), cv::Size(static_cast<int>(a), static_cast<int>(b)), -s.rollDeg, 0, 360, s.skin,
                    cv::FILLED, cv::LINE_AA);
        const float t = -s.rollDeg * static_cast<float>(CV_PI) / 180.0f;
        auto rot = [&](cv::Point2f v) {
            return s.face + cv::Point2f(v.x * std::cos(t) - v.y * std::sin(t), v.x * std::sin(t) + v.y * std::cos(t));
        };
        const int eye = std::max(1, static_cast<int>(0.12f * s.faceRadius));
        cv::circle(img, ip(rot({-0.35f * s.faceRadius, -0.2f * s.faceRadius})), eye, cv::Scalar(30, 30, 30), cv::FILLED);
        cv::circle(img, ip(rot({0.35f * s.faceRadius, -0.2f * s.faceRadius})), eye, cv::Scalar(30, 30, 30), cv::FILLED);
        cv::ellipse(img, ip(rot({0, 0.5f * s.faceRadius})), cv::Size(static_cast<int>(0.3f * s.faceRadius), eye), -s.rollDeg, 0,
                    360, cv::Scalar(70, 60, 150), cv::FILLED);
        // Hair on top.
        cv::ellipse(img, ip(rot({0, -0.9f * s.faceRadius})), cv::Size(static_cast<int>(a), static_cast<int>(0.35f * b)),
                    -s.rollDeg, 180, 360, cv::Scalar(30, 40, 50), cv::FILLED, cv::LINE_AA);
    }
    if (s.leftInFront) {
        drawArm(img, s, s.right);
        drawArm(img, s, s.left);
    } else {
        drawArm(img, s, s.left);
        drawArm(img, s, s.right);
    }
    return img;
}

}  // namespace hd::test
