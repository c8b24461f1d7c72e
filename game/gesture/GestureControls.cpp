#include "gesture/GestureControls.h"

#include <algorithm>
#include <cmath>

namespace hd {

namespace {
bool measured(const PartEstimate& e) {
    return e.state == TrackState::Tracking && std::isfinite(e.x) && std::isfinite(e.y);
}
}  // namespace

GestureSettings gestureSettingsFrom(const InputConfig& config, bool mirrored) {
    GestureSettings s;
    s.mirrored = mirrored;
    s.speedLimit = config.keyboard;
    s.buttons = config.handButtons;
    s.steering.wheel.fullLeftRad = s.steering.wheel.fullRightRad = config.gestures.fullLockDeg * kDegToRad;
    s.steering.deadZoneRad = config.gestures.deadZoneDeg * kDegToRad;
    s.pedals.hysteresisFaceRadii = config.gestures.zoneHysteresis;
    return s;
}

GestureControls::GestureControls(GestureSettings settings)
    : settings_(settings),
      wheel_(settings.steering),
      zones_(settings.pedals),
      buttons_(settings.buttons),
      lock_(settings.speedLimit),
      faceX_(settings.facePositionFilter),
      faceY_(settings.facePositionFilter),
      faceR_(settings.faceRadiusFilter) {
    body_.mirrored = settings.mirrored;
}

void GestureControls::reset() { *this = GestureControls(settings_); }

float GestureControls::steerFromHand(const MotionFrame& m, double dtS) {
    const FailsafeSettings& f = settings_.failsafe;
    wheelDtS_ += dtS;
    const PartEstimate& hand = m[PartId::RightHand];
    if (hasBody_ && measured(hand)) {
        if (steerWasMissing_) {
            // Back after a long absence: read the wheel afresh rather than unwrap across the gap.
            if (steerMissingS_ > f.steerCentreS) wheel_.reset();
            steerAtReturn_ = steerOut_;
            steerSinceReturnS_ = 0.0;
            steerWasMissing_ = false;
        }
        steerMissingS_ = 0.0;
        const float measuredSteer = wheel_.update(body_.toBody(hand.x, hand.y), wheelDtS_);
        wheelDtS_ = 0.0;
        steerSinceReturnS_ += dtS;
        const double u = f.resumeBlendS > 0.0f ? std::clamp(steerSinceReturnS_ / f.resumeBlendS, 0.0, 1.0) : 1.0;
        steerOut_ = static_cast<float>(measuredSteer + (steerAtReturn_ - measuredSteer) * (1.0 - u));
        return steerOut_;
    }
    if (!steerWasMissing_) {
        steerAtLoss_ = steerOut_;
        steerWasMissing_ = true;
    }
    steerMissingS_ += dtS;
    const double ramp = std::max(1e-3, static_cast<double>(f.steerCentreS - f.steerHoldS));
    const double keep = std::clamp(1.0 - (steerMissingS_ + 1e-6 - f.steerHoldS) / ramp, 0.0, 1.0);
    steerOut_ = static_cast<float>(steerAtLoss_ * keep);
    return steerOut_;
}

PedalChoice GestureControls::pedalsFromHand(const MotionFrame& m, double dtS) {
    const PartEstimate& hand = m[PartId::LeftHand];
    if (hasBody_ && measured(hand)) {
        if (pedalWasMissing_) zones_.reset();
        pedalWasMissing_ = false;
        pedalMissingS_ = 0.0;
        return zones_.update(body_.toBody(hand.x, hand.y).y);
    }
    pedalWasMissing_ = true;
    pedalMissingS_ += dtS;
    PedalChoice c;
    // Brake with brake 0 means full brake (PedalLogic).
    // The tolerance keeps frame-time sums (30 x 1/30 s) from landing a frame late.
    c.zone = pedalMissingS_ + 1e-6 >= settings_.failsafe.brakeAfterS ? PedalZone::Brake : PedalZone::Neutral;
    return c;
}

Controls GestureControls::update(const MotionFrame& m, double dtS, float speedMps) {
    if (!std::isfinite(dtS) || dtS < 0.0) dtS = 0.0;
    dtS = std::min(dtS, 1.0);
    if (!std::isfinite(speedMps)) speedMps = 0.0f;

    const PartEstimate& face = m[PartId::Face];
    if (measured(face) && std::isfinite(face.radius) && face.radius > 1.0f) {
        body_.faceX = faceX_.filter(face.x, dtS);
        body_.faceY = faceY_.filter(face.y, dtS);
        body_.faceRadiusPx = faceR_.filter(face.radius, dtS);
        hasBody_ = true;
    }
    const float steer = steerFromHand(m, dtS) * lock_.lockAt(speedMps);
    const PedalChoice pedals = pedalsFromHand(m, dtS);
    buttons_.update(m);

    Controls c;
    c.steer = steer;
    c.zone = pedals.zone;
    c.throttle = pedals.throttle;
    c.brake = pedals.brake;
    controls_ = sanitized(c);

    // The view, in image pixels.
    GestureView& v = view_;
    v.hasBody = hasBody_;
    v.faceX = body_.faceX;
    v.faceY = body_.faceY;
    v.faceRadiusPx = body_.faceRadiusPx;
    const WheelGeometry& w = settings_.steering.wheel;
    const BodyPoint hub = body_.toImage(w.hub);
    v.hubX = hub.x;
    v.hubY = hub.y;
    v.wheelRadiusPx = w.radius * body_.faceRadiusPx;
    // Body x points the other way from image x when the image is not mirrored.
    v.restAngleRad = body_.mirrored ? w.restAngleRad : 3.14159265f - w.restAngleRad;
    v.wheelAngleRad = wheel_.wheelAngleRad();
    v.steer = controls_.steer;
    for (std::size_t i = 0; i < 3; ++i)
        v.zoneBorderYPx[i] = body_.faceY + settings_.pedals.bordersFaceRadii[i] * body_.faceRadiusPx;
    const PartEstimate& left = m[PartId::LeftHand];
    v.bandX = measured(left) ? left.x : body_.toImage({-2.6f, 0.0f}).x;
    v.bandHalfWidthPx = 1.2f * body_.faceRadiusPx;
    v.zone = controls_.zone;
    v.pedalDepth = pedals.depth;
    v.rightMissing = steerWasMissing_;
    v.leftMissing = pedalWasMissing_;

    if (!hasBody_) status_ = "no face found yet: look at the camera";
    else if (v.rightMissing && v.leftMissing) status_ = "both hands missing: steering centres, braking";
    else if (v.rightMissing) status_ = "right hand missing: steering centres";
    else if (v.leftMissing) status_ = pedals.zone == PedalZone::Brake ? "left hand missing: braking" : "left hand missing: pedals neutral";
    else status_.clear();
    return controls_;
}

}  // namespace hd
