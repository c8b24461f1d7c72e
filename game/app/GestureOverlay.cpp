#include "app/GestureOverlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <opencv2/imgproc.hpp>
#include <string>

#include "tracker/TrackerOverlay.h"

namespace hd {

namespace {

cv::Point pt(float x, float y) { return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))}; }

bool finite(std::initializer_list<float> values) {
    return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); });
}

/// Fills `rect` (clipped to the image) with `color` at `alpha` over what is there.
void blendRect(cv::Mat& bgr, cv::Rect rect, const cv::Scalar& color, double alpha) {
    rect &= cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (rect.empty()) return;
    cv::Mat roi = bgr(rect);
    const cv::Mat fill(roi.size(), roi.type(), color);
    cv::addWeighted(fill, alpha, roi, 1.0 - alpha, 0.0, roi);
}

/// Text on a dark box, so that it reads over any picture.
void label(cv::Mat& bgr, const std::string& text, cv::Point origin, double font, const cv::Scalar& color, int thick) {
    int base = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, thick, &base);
    blendRect(bgr, cv::Rect(origin.x - 3, origin.y - ts.height - 3, ts.width + 6, ts.height + base + 6),
              cv::Scalar(0, 0, 0), 0.6);
    cv::putText(bgr, text, origin, cv::FONT_HERSHEY_SIMPLEX, font, color, thick, cv::LINE_AA);
}

// Zone colours: the HUD's (Hud.cpp), in BGR.
struct ZoneStyle {
    PedalZone zone;
    const char* letter;
    cv::Scalar color;
};
const std::array<ZoneStyle, 4> kZones = {{{PedalZone::Forward, "F", {70, 200, 40}},
                                          {PedalZone::Neutral, "N", {40, 200, 230}},
                                          {PedalZone::Brake, "B", {40, 60, 230}},
                                          {PedalZone::Reverse, "R", {240, 130, 70}}}};

void drawZoneBands(cv::Mat& bgr, const GestureView& v, int thick, double font) {
    const auto& b = v.zoneBorderYPx;
    if (!finite({b[0], b[1], b[2], v.bandX, v.bandHalfWidthPx}) || !std::is_sorted(b.begin(), b.end())) return;
    // Forward and Reverse are open-ended (any row above / below); draw them as tall as the two inner
    // bands on average, which is where a hand usually is.
    const float outer = std::max(0.5f * (b[2] - b[0]), 8.0f);
    const std::array<float, 5> rows = {b[0] - outer, b[0], b[1], b[2], b[2] + outer};
    const float half = std::max(v.bandHalfWidthPx, 4.0f);
    const int x0 = static_cast<int>(std::lround(v.bandX - half)), x1 = static_cast<int>(std::lround(v.bandX + half));
    for (std::size_t i = 0; i < kZones.size(); ++i) {
        const int y0 = static_cast<int>(std::lround(rows[i])), y1 = static_cast<int>(std::lround(rows[i + 1]));
        if (y1 <= y0) continue;
        const bool lit = v.zone == kZones[i].zone;
        const cv::Rect band(x0, y0, x1 - x0, y1 - y0);
        blendRect(bgr, band, kZones[i].color, lit ? 0.55 : 0.15);
        cv::rectangle(bgr, band, lit ? kZones[i].color : cv::Scalar(150, 150, 150), lit ? thick + 1 : 1, cv::LINE_AA);
        int base = 0;
        const cv::Size ts = cv::getTextSize(kZones[i].letter, cv::FONT_HERSHEY_SIMPLEX, font, thick, &base);
        if (ts.height + 2 > y1 - y0) continue;  // too thin to label
        cv::putText(bgr, kZones[i].letter, cv::Point(x0 + 3, (y0 + y1 + ts.height) / 2), cv::FONT_HERSHEY_SIMPLEX, font,
                    lit ? cv::Scalar(255, 255, 255) : cv::Scalar(200, 200, 200), thick, cv::LINE_AA);
    }
}

void drawWheel(cv::Mat& bgr, const GestureView& v, int thick, double font) {
    if (!finite({v.hubX, v.hubY, v.wheelRadiusPx, v.restAngleRad, v.wheelAngleRad}) || v.wheelRadiusPx < 1.0f) return;
    const cv::Point hub = pt(v.hubX, v.hubY);
    const float r = v.wheelRadiusPx;
    cv::circle(bgr, hub, static_cast<int>(std::lround(r)), cv::Scalar(235, 235, 235), thick, cv::LINE_AA);
    // Turning right moves the steering hand down the rim: image angles grow downwards on the right
    // half of the rim (y down) and shrink on the left half.
    const float sense = std::cos(v.restAngleRad) >= 0.0f ? 1.0f : -1.0f;
    const float rest = v.restAngleRad, now = v.restAngleRad + sense * v.wheelAngleRad;
    cv::line(bgr, hub, pt(v.hubX + std::cos(rest) * r, v.hubY + std::sin(rest) * r), cv::Scalar(150, 150, 150), 1,
             cv::LINE_AA);
    const cv::Point tip = pt(v.hubX + std::cos(now) * r, v.hubY + std::sin(now) * r);
    const cv::Scalar spoke(0, 200, 255);
    cv::line(bgr, hub, tip, spoke, thick + 1, cv::LINE_AA);
    cv::circle(bgr, tip, std::max(3, static_cast<int>(std::lround(0.1f * r))), spoke, cv::FILLED, cv::LINE_AA);
    cv::circle(bgr, hub, std::max(3, static_cast<int>(std::lround(0.08f * r))), spoke, cv::FILLED, cv::LINE_AA);
    char text[32];
    std::snprintf(text, sizeof text, "steer %+.2f", static_cast<double>(std::isfinite(v.steer) ? v.steer : 0.0f));
    cv::putText(bgr, text, pt(v.hubX - r, v.hubY + r + 14.0f * static_cast<float>(font)), cv::FONT_HERSHEY_SIMPLEX,
                font, spoke, thick, cv::LINE_AA);
}

}  // namespace

void drawGestureOverlay(cv::Mat& bgr, const MotionFrame& motion, const GestureView& view) {
    if (bgr.empty() || bgr.type() != CV_8UC3) return;
    const int thick = std::max(1, bgr.cols / 320);
    const double font = 0.45 * std::max(1, bgr.cols / 320);
    if (view.hasBody) {
        drawZoneBands(bgr, view, thick, font);
        drawWheel(bgr, view, thick, font);
    }
    drawTrackerOverlay(bgr, motion);  // the parts on top: they are what everything above is made from
    const int line = static_cast<int>(std::lround(28.0 * font));
    int y = line;
    const cv::Scalar warn(40, 40, 255);
    if (!view.hasBody) {
        label(bgr, "no body reference", cv::Point(6, y), font, cv::Scalar(220, 220, 220), thick);
        return;
    }
    if (view.rightMissing) {
        label(bgr, "right hand missing", cv::Point(6, y), font, warn, thick);
        y += line;
    }
    if (view.leftMissing) label(bgr, "left hand missing", cv::Point(6, y), font, warn, thick);
}

}  // namespace hd
