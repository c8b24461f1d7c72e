#pragma once
// SteeringWheel: the right hand turns a virtual wheel, as it would a real one. The wheel angle is
// the hand's angle around the hub relative to its rest angle, followed continuously through the
// +-180 degree wrap (a hand that goes on turning is not thrown back to the other side), filtered
// against tracker jitter (One Euro), and mapped to `steer` through the full-lock angle.
//
// Geometry is in body units (BodyFrame.h): face radii from the face centre, x to the person's
// right, y down, where the face radius is the tracker's (which takes in hair and ears: 1.235 times
// the drawn face's mean semi-axis on the project's synthetic driver). Defaults come from the body:
// a seated driver's wheel hub sits about 3.9 tracked face radii below the face centre, the
// gripping hand about 1.4 from the hub (synth/BodyModel.h, measured through the tracker); a
// calibration profile replaces them.

#include "gesture/BodyFrame.h"
#include "gesture/OneEuroFilter.h"

namespace hd {

inline constexpr float kDegToRad = 0.017453292519943295f;

struct WheelGeometry {
    BodyPoint hub{0.0f, 3.88f};       ///< hub, body units
    float radius = 1.38f;             ///< rim: distance of the gripping hand from the hub, face radii
    float restAngleRad = 0.0f;        ///< the hand's angle about the hub at rest (0: level with the hub, on the person's right)
    float fullRightRad = 120.0f * kDegToRad;  ///< hand travel for full right lock, rad (> 0)
    float fullLeftRad = 120.0f * kDegToRad;   ///< hand travel for full left lock, rad (> 0)
    // GestureProfile's defaulted == needs it (GCC let the deleted one pass; clang rejects it).
    bool operator==(const WheelGeometry&) const = default;
};

struct SteeringSettings {
    WheelGeometry wheel;
    float deadZoneRad = 2.0f * kDegToRad;  ///< wheel angles this small give steer 0
    /// A hand nearer the hub than this share of the rim radius has no meaningful angle (it is
    /// passing through the hub): the wheel keeps its last angle until the hand leaves that disk.
    float hubHoldShare = 0.35f;
    /// Jitter filter on the wheel angle (rad). At rest the cut-off is 1.2 Hz; at 3 rad/s (a brisk
    /// turn) it is about 7 Hz, i.e. ~20 ms of lag.
    OneEuroSettings filter{1.2f, 2.0f, 1.0f};
};

/// Angle of `hand` about `hub` in body units, rad in (-pi, pi]: 0 = level with the hub on the
/// person's right, + = below it (the right hand goes down when turning right).
float handAngleRad(BodyPoint hub, BodyPoint hand);
/// `a` wrapped into (-pi, pi].
float wrapAngleRad(float a);
/// The angle equal to `raw` modulo 2 pi that is nearest to `previous` (continuous tracking).
float unwrapAngleRad(float previous, float raw);
/// Wheel angle (rad, + right) to steer -1..1: the dead zone removed, then scaled by the full-lock
/// travel of its side, clamped.
float wheelToSteer(float wheelAngleRad, const WheelGeometry& wheel, float deadZoneRad);
/// The inverse of wheelToSteer outside the dead zone: the wheel angle that gives `steer`.
float steerToWheel(float steer, const WheelGeometry& wheel, float deadZoneRad);

class SteeringWheel {
public:
    explicit SteeringWheel(SteeringSettings settings = {}) : settings_(settings), filter_(settings.filter) {}

    /// One measurement of the right hand (body units), `dtS` after the previous one. Returns the
    /// steer it gives (-1..1, before any speed limit).
    float update(BodyPoint hand, double dtS);
    /// The filtered, unwrapped wheel angle, rad (+ = right).
    float wheelAngleRad() const { return filter_.primed() ? filter_.value() : 0.0f; }
    float steer() const { return wheelToSteer(wheelAngleRad(), settings_.wheel, settings_.deadZoneRad); }
    /// Forgets the angle history (after the hand was lost for a while): the next hand position is
    /// read afresh within (-pi, pi] of the rest angle.
    void reset();
    const SteeringSettings& settings() const { return settings_; }

private:
    SteeringSettings settings_;
    OneEuroFilter filter_;
    bool primed_ = false;
    float unwrapped_ = 0.0f;  ///< raw wheel angle, unwrapped, rad
};

}  // namespace hd
