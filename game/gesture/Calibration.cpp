#include "gesture/Calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gesture/BodyFrame.h"
#include "gesture/SteeringWheel.h"

namespace hd {

namespace {

/// Of each step only the last part counts: the player is still moving into the pose at its start.
constexpr double kSettledS = 1.2;
constexpr float kMinLockRad = 20.0f * kDegToRad;
constexpr float kMinZoneGapFaceRadii = 0.3f;

bool measured(const PartEstimate& e) { return e.state == TrackState::Tracking && std::isfinite(e.x) && std::isfinite(e.y); }

float median(std::vector<float> v) {
    if (v.empty()) return std::nanf("");
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

const CalibrationPrompt& promptOf(CalibrationStep step) {
    for (const auto& p : calibrationSequence())
        if (p.step == step) return p;
    return calibrationSequence().front();
}

/// Least-squares circle through points (Kasa's fit): x^2 + y^2 + D x + E y + F = 0.
bool fitCircle(const std::vector<BodyPoint>& pts, BodyPoint& centre, float& radius) {
    if (pts.size() < 3) return false;
    double sxx = 0, sxy = 0, syy = 0, sx = 0, sy = 0, sxz = 0, syz = 0, sz = 0;
    for (const BodyPoint& p : pts) {
        const double x = p.x, y = p.y, z = x * x + y * y;
        sxx += x * x, sxy += x * y, syy += y * y, sx += x, sy += y, sxz += x * z, syz += y * z, sz += z;
    }
    const double n = static_cast<double>(pts.size());
    // Normal equations [sxx sxy sx; sxy syy sy; sx sy n] [D E F]' = -[sxz syz sz]'.
    const double a[3][3] = {{sxx, sxy, sx}, {sxy, syy, sy}, {sx, sy, n}};
    const double b[3] = {-sxz, -syz, -sz};
    auto det3 = [](const double m[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det3(a);
    if (!(std::fabs(d) > 1e-12)) return false;
    double sol[3];
    for (int c = 0; c < 3; ++c) {  // Cramer's rule: three unknowns
        double m[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = j == c ? b[i] : a[i][j];
        sol[c] = det3(m) / d;
    }
    centre = {static_cast<float>(-sol[0] / 2), static_cast<float>(-sol[1] / 2)};
    const double r2 = sol[0] * sol[0] / 4 + sol[1] * sol[1] / 4 - sol[2];
    if (!(r2 > 0)) return false;
    radius = static_cast<float>(std::sqrt(r2));
    return std::isfinite(radius);
}

}  // namespace

const std::vector<CalibrationPrompt>& calibrationSequence() {
    static const std::vector<CalibrationPrompt> kSteps = {
        {CalibrationStep::Rest, 0.0, 2.5, "hold the wheel at rest, the left hand at rest"},
        {CalibrationStep::FullLeft, 2.5, 5.5, "turn the wheel to full left and hold it"},
        {CalibrationStep::FullRight, 5.5, 8.5, "turn the wheel to full right and hold it"},
        {CalibrationStep::Raise, 8.5, 10.5, "wheel at rest; raise the left hand high (full throttle)"},
        {CalibrationStep::Neutral, 10.5, 12.5, "left hand back at rest (hold speed)"},
        {CalibrationStep::Brake, 12.5, 14.5, "left hand lower (brake)"},
        {CalibrationStep::Lower, 14.5, 16.5, "left hand lowest (reverse)"},
        {CalibrationStep::OpenHand, 16.5, 18.5, "left hand back at rest, open"},
        {CalibrationStep::Fist, 18.5, 20.5, "left hand: make a fist"},
    };
    return kSteps;
}

double calibrationDurationS() { return calibrationSequence().back().endS; }

const CalibrationPrompt* calibrationPromptAt(double t) {
    for (const auto& p : calibrationSequence())
        if (t >= p.startS && t < p.endS) return &p;
    return nullptr;
}

void Calibration::add(const MotionFrame& m) {
    if (t0_ < 0.0) t0_ = m.timeS;
    samples_.push_back({m.timeS - t0_, m[PartId::Face], m[PartId::RightHand], m[PartId::LeftHand]});
}

bool Calibration::complete() const { return !samples_.empty() && samples_.back().t >= calibrationDurationS() - 0.1; }

std::expected<GestureProfile, std::string> Calibration::finish() const {
    // The body reference: the player sits still during calibration, so one median face will do.
    std::vector<float> fx, fy, fr;
    for (const Sample& s : samples_)
        if (measured(s.face) && s.face.radius > 1.0f) fx.push_back(s.face.x), fy.push_back(s.face.y), fr.push_back(s.face.radius);
    if (fx.size() < samples_.size() / 2 || fx.empty())
        return std::unexpected(std::string("calibration: the face was found in too few frames (") + std::to_string(fx.size()) + " of " +
                               std::to_string(samples_.size()) + "): face the camera");
    const BodyFrame body{median(fx), median(fy), median(fr), mirrored_};
    auto settled = [](const Sample& s, CalibrationStep step) {
        const CalibrationPrompt& p = promptOf(step);
        return s.t >= p.endS - kSettledS && s.t < p.endS;
    };

    // Wheel: a circle through the right hand over the three wheel steps.
    std::vector<BodyPoint> wheelPts;
    for (const Sample& s : samples_)
        if (s.t < promptOf(CalibrationStep::FullRight).endS && measured(s.right)) wheelPts.push_back(body.toBody(s.right.x, s.right.y));
    GestureProfile p;
    if (!fitCircle(wheelPts, p.wheel.hub, p.wheel.radius) || p.wheel.radius > 6.0f || p.wheel.radius < 0.3f)
        return std::unexpected(std::string("calibration: the right hand's path is not a wheel (turn it full left and full right, hands on the rim)"));
    std::vector<float> rest;
    for (const Sample& s : samples_)
        if (settled(s, CalibrationStep::Rest) && measured(s.right)) rest.push_back(handAngleRad(p.wheel.hub, body.toBody(s.right.x, s.right.y)));
    if (rest.size() < 5) return std::unexpected(std::string("calibration: rest: the right hand was not seen"));
    p.wheel.restAngleRad = median(rest);
    // Full lock: follow the angle continuously from rest, as the wheel itself does.
    // A hand lost during a fast swing can make consecutive samples more than half a turn apart,
    // and the continuous angle then lands on the wrong side; the plain angle (right for locks
    // under half a turn) is used in that case.
    std::vector<float> left, right, leftRaw, rightRaw;
    float unwrapped = 0.0f;
    for (const Sample& s : samples_) {
        if (s.t >= promptOf(CalibrationStep::FullRight).endS || !measured(s.right)) continue;
        const float raw = wrapAngleRad(handAngleRad(p.wheel.hub, body.toBody(s.right.x, s.right.y)) - p.wheel.restAngleRad);
        unwrapped = unwrapAngleRad(unwrapped, raw);
        if (settled(s, CalibrationStep::FullLeft)) left.push_back(unwrapped), leftRaw.push_back(raw);
        if (settled(s, CalibrationStep::FullRight)) right.push_back(unwrapped), rightRaw.push_back(raw);
    }
    float l = -median(left), r = median(right);
    if (!(l > 0.0f)) l = -median(leftRaw);
    if (!(r > 0.0f)) r = median(rightRaw);
    char buf[160];
    if (!(l >= kMinLockRad)) {
        std::snprintf(buf, sizeof buf, "calibration: full left: the wheel turned %.0f degrees left, expected at least %.0f",
                      std::isfinite(l) ? static_cast<double>(l / kDegToRad) : 0.0, static_cast<double>(kMinLockRad / kDegToRad));
        return std::unexpected(std::string(buf));
    }
    if (!(r >= kMinLockRad)) {
        std::snprintf(buf, sizeof buf, "calibration: full right: the wheel turned %.0f degrees right, expected at least %.0f",
                      std::isfinite(r) ? static_cast<double>(r / kDegToRad) : 0.0, static_cast<double>(kMinLockRad / kDegToRad));
        return std::unexpected(std::string(buf));
    }
    p.wheel.fullLeftRad = l;
    p.wheel.fullRightRad = r;

    // Pedals: the four heights the left hand held.
    const CalibrationStep zones[4] = {CalibrationStep::Raise, CalibrationStep::Neutral, CalibrationStep::Brake, CalibrationStep::Lower};
    const char* names[4] = {"raise", "neutral", "brake", "lower"};
    float h[4];
    for (int k = 0; k < 4; ++k) {
        std::vector<float> ys;
        for (const Sample& s : samples_)
            if (settled(s, zones[k]) && measured(s.left)) ys.push_back(body.toBody(s.left.x, s.left.y).y);
        if (ys.size() < 5) return std::unexpected(std::string("calibration: ") + names[k] + ": the left hand was not seen");
        h[k] = median(ys);
        if (k > 0 && !(h[k] - h[k - 1] >= kMinZoneGapFaceRadii)) {
            std::snprintf(buf, sizeof buf, "calibration: %s: the left hand must be lower than at %s (%.2f vs %.2f face radii below the face)",
                          names[k], names[k - 1], static_cast<double>(h[k]), static_cast<double>(h[k - 1]));
            return std::unexpected(std::string(buf));
        }
    }
    for (int k = 0; k < 3; ++k) p.zoneBordersFaceRadii[static_cast<std::size_t>(k)] = 0.5f * (h[k] + h[k + 1]);
    // The raised hand is full throttle.
    p.forwardFullDepthFaceRadii = std::max(0.1f, p.zoneBordersFaceRadii[0] - h[0]);
    return p;
}

std::string Calibration::shapeReport() const {
    auto share = [&](CalibrationStep step, HandShape want) {
        const CalibrationPrompt& p = promptOf(step);
        int seen = 0, right = 0;
        for (const Sample& s : samples_) {
            if (s.t < p.endS - kSettledS || s.t >= p.endS || !measured(s.left)) continue;
            ++seen;
            right += s.left.shape == want ? 1 : 0;
        }
        return seen ? 100.0 * right / seen : 0.0;
    };
    const double open = share(CalibrationStep::OpenHand, HandShape::Open), fist = share(CalibrationStep::Fist, HandShape::Fist);
    char buf[240];
    std::snprintf(buf, sizeof buf, "hand shapes: the open hand was read as open in %.0f %% of the frames, the fist as a fist in %.0f %%%s\n",
                  open, fist, open < 50.0 || fist < 50.0 ? " (under half: hand-shape buttons may misfire; try better light)" : "");
    return buf;
}

std::string Calibration::describe(const GestureProfile& p) {
    char buf[400];
    const auto& b = p.zoneBordersFaceRadii;
    std::snprintf(buf, sizeof buf,
                  "wheel: hub %.2f face radii below the face and %.2f to your right, rim %.2f face radii; full left %.0f deg, full right %.0f deg\n"
                  "pedal zones (face radii below the face): forward above %.2f (full throttle at %.2f), neutral to %.2f, brake to %.2f, reverse below\n",
                  static_cast<double>(p.wheel.hub.y), static_cast<double>(p.wheel.hub.x), static_cast<double>(p.wheel.radius),
                  static_cast<double>(p.wheel.fullLeftRad / kDegToRad), static_cast<double>(p.wheel.fullRightRad / kDegToRad),
                  static_cast<double>(b[0]), static_cast<double>(b[0] - p.forwardFullDepthFaceRadii), static_cast<double>(b[1]),
                  static_cast<double>(b[2]));
    return buf;
}

}  // namespace hd
