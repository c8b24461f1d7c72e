// Unit tests of the gesture module: filter lag, wheel geometry, zone hysteresis, failsafe timings,
// scale invariance, shape buttons. Pure: no tracker, no camera, no clock.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gesture/GestureControls.h"
#include "gesture/OneEuroFilter.h"
#include "gesture/PedalZones.h"
#include "gesture/SteeringWheel.h"

namespace hd {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr double kDt = 1.0 / 30.0;

// ---- One Euro filter ------------------------------------------------------------------------

TEST(OneEuroFilter, FirstSampleUnchangedAndConstantStaysConstant) {
    OneEuroFilter f;
    EXPECT_FLOAT_EQ(f.filter(3.0f, kDt), 3.0f);
    for (int i = 0; i < 10; ++i) EXPECT_FLOAT_EQ(f.filter(3.0f, kDt), 3.0f);
}

TEST(OneEuroFilter, StepSettlesWithinAFewFramesAtTheWheelSettings) {
    // A 1 rad step (a quick turn): the filter's speed term opens the cut-off, so 90 % of the step
    // is reached in under 150 ms at 30 fps.
    OneEuroFilter f(SteeringSettings{}.filter);
    f.filter(0.0f, kDt);
    int frames = 0;
    while (f.filter(1.0f, kDt) < 0.9f && frames < 100) ++frames;
    EXPECT_LE((frames + 1) * kDt, 0.15);
}

TEST(OneEuroFilter, RampLagIsSmall) {
    // A steady 2 rad/s turn (a brisk steering motion): the output trails by less than 40 ms of motion.
    OneEuroFilter f(SteeringSettings{}.filter);
    float out = 0.0f;
    const double rate = 2.0;
    for (int i = 0; i <= 60; ++i) out = f.filter(static_cast<float>(rate * i * kDt), kDt);
    const double lagS = (rate * 60 * kDt - out) / rate;
    EXPECT_GT(lagS, 0.0);
    EXPECT_LT(lagS, 0.04);
}

TEST(OneEuroFilter, JitterAtRestIsReduced) {
    // +-0.05 rad alternating noise at rest comes out at least 3x smaller.
    OneEuroFilter f(SteeringSettings{}.filter);
    float maxDev = 0.0f;
    for (int i = 0; i < 90; ++i) {
        const float v = f.filter(i % 2 ? 0.05f : -0.05f, kDt);
        if (i > 30) maxDev = std::max(maxDev, std::fabs(v));
    }
    EXPECT_LT(maxDev, 0.05f / 3.0f);
}

TEST(OneEuroFilter, BadTimeStepsKeepTheLastValue) {
    OneEuroFilter f;
    f.filter(1.0f, kDt);
    EXPECT_FLOAT_EQ(f.filter(5.0f, 0.0), 1.0f);
    EXPECT_FLOAT_EQ(f.filter(5.0f, -1.0), 1.0f);
    EXPECT_FLOAT_EQ(f.filter(std::nanf(""), kDt), 1.0f);
}

// ---- Wheel geometry -------------------------------------------------------------------------

TEST(SteeringWheel, AnglesWrapAndUnwrap) {
    EXPECT_NEAR(wrapAngleRad(3.0f * kPi), kPi, 1e-5f);
    EXPECT_NEAR(wrapAngleRad(-kPi), kPi, 1e-5f);  // (-pi, pi]
    EXPECT_NEAR(unwrapAngleRad(170.0f * kDegToRad, -170.0f * kDegToRad), 190.0f * kDegToRad, 1e-4f);
    EXPECT_NEAR(unwrapAngleRad(-170.0f * kDegToRad, 170.0f * kDegToRad), -190.0f * kDegToRad, 1e-4f);
    EXPECT_NEAR(handAngleRad({0, 0}, {1, 0}), 0.0f, 1e-6f);
    EXPECT_NEAR(handAngleRad({0, 0}, {0, 1}), kPi / 2, 1e-6f);  // below the hub: turning right
}

TEST(SteeringWheel, SteerMappingDeadZoneFullLockAndInverse) {
    WheelGeometry w;
    const float dz = 2.0f * kDegToRad;
    EXPECT_EQ(wheelToSteer(1.0f * kDegToRad, w, dz), 0.0f);
    EXPECT_FLOAT_EQ(wheelToSteer(120.0f * kDegToRad, w, dz), 1.0f);
    EXPECT_FLOAT_EQ(wheelToSteer(-150.0f * kDegToRad, w, dz), -1.0f);
    EXPECT_NEAR(wheelToSteer(61.0f * kDegToRad, w, dz), 0.5f, 1e-5f);
    for (float s : {-0.9f, -0.3f, 0.05f, 0.5f, 1.0f}) EXPECT_NEAR(wheelToSteer(steerToWheel(s, w, dz), w, dz), s, 1e-5f);
}

/// Right hand on the default wheel at wheel angle `deg` (body units).
BodyPoint onWheel(float deg, const WheelGeometry& w = {}) {
    const float a = w.restAngleRad + deg * kDegToRad;
    return {w.hub.x + w.radius * std::cos(a), w.hub.y + w.radius * std::sin(a)};
}

TEST(SteeringWheel, FollowsTheHandThroughTheHalfTurnWrap) {
    SteeringSettings s;
    s.filter = {1000.0f, 0.0f, 1.0f};  // no smoothing: test the geometry
    SteeringWheel wheel(s);
    for (float deg = 0.0f; deg <= 200.0f; deg += 5.0f) wheel.update(onWheel(deg), kDt);
    EXPECT_NEAR(wheel.wheelAngleRad() / kDegToRad, 200.0f, 0.5f);
    EXPECT_FLOAT_EQ(wheel.steer(), 1.0f);
    for (float deg = 200.0f; deg >= -200.0f; deg -= 5.0f) wheel.update(onWheel(deg), kDt);
    EXPECT_NEAR(wheel.wheelAngleRad() / kDegToRad, -200.0f, 0.5f);
    EXPECT_FLOAT_EQ(wheel.steer(), -1.0f);
}

TEST(SteeringWheel, HandPassingThroughTheHubKeepsTheAngle) {
    SteeringSettings s;
    s.filter = {1000.0f, 0.0f, 1.0f};
    SteeringWheel wheel(s);
    wheel.update(onWheel(30.0f), kDt);
    const WheelGeometry& w = s.wheel;
    // Straight across the hub to the other side: inside the hold disk nothing changes.
    for (float t = -0.3f; t <= 0.3f; t += 0.05f) {
        wheel.update({w.hub.x + t * w.radius, w.hub.y + 0.01f}, kDt);
        EXPECT_NEAR(wheel.wheelAngleRad() / kDegToRad, 30.0f, 0.5f);
    }
}

// ---- Pedal zones ----------------------------------------------------------------------------

TEST(PedalZones, PlainBordersPickTheFourZones) {
    PedalZoneSettings s;
    const auto& b = s.bordersFaceRadii;
    EXPECT_EQ(zoneAt(b[0] - 0.01f, s), PedalZone::Forward);
    EXPECT_EQ(zoneAt(b[0] + 0.01f, s), PedalZone::Neutral);
    EXPECT_EQ(zoneAt(b[1] + 0.01f, s), PedalZone::Brake);
    EXPECT_EQ(zoneAt(b[2] + 0.01f, s), PedalZone::Reverse);
}

TEST(PedalZones, HysteresisAtEveryBorderBothWays) {
    PedalZoneSettings s;
    const float hy = s.hysteresisFaceRadii;
    const PedalZone order[4] = {PedalZone::Forward, PedalZone::Neutral, PedalZone::Brake, PedalZone::Reverse};
    for (int k = 0; k < 3; ++k) {
        const float b = s.bordersFaceRadii[static_cast<std::size_t>(k)];
        PedalZones z(s);
        z.update(b - 0.5f * hy - 0.3f);  // clearly above the border (smaller height)
        ASSERT_EQ(z.zone(), order[k]);
        // Resting on the border, jittering inside the band: no change.
        for (int i = 0; i < 20; ++i) EXPECT_EQ(z.update(b + (i % 2 ? 0.9f : -0.9f) * hy).zone, order[k]);
        EXPECT_EQ(z.update(b + 1.1f * hy).zone, order[k + 1]);
        // And back up: stays below until past the band the other way.
        for (int i = 0; i < 20; ++i) EXPECT_EQ(z.update(b + (i % 2 ? 0.9f : -0.9f) * hy).zone, order[k + 1]);
        EXPECT_EQ(z.update(b - 1.1f * hy).zone, order[k]);
    }
}

TEST(PedalZones, FastMoveAcrossTwoZonesLandsInTheRightOne) {
    PedalZones z;
    z.update(2.0f);
    EXPECT_EQ(z.update(6.0f).zone, PedalZone::Reverse);
    EXPECT_EQ(z.update(2.0f).zone, PedalZone::Forward);
}

TEST(PedalZones, DepthScalesThrottleAndBrakeAndInverts) {
    PedalZoneSettings s;
    const PedalChoice atBorder = pedalsFor(PedalZone::Forward, s.bordersFaceRadii[0], s);
    EXPECT_FLOAT_EQ(atBorder.throttle, s.minThrottle);
    EXPECT_FLOAT_EQ(pedalsFor(PedalZone::Forward, 0.0f, s).throttle, 1.0f);
    EXPECT_FLOAT_EQ(pedalsFor(PedalZone::Brake, s.bordersFaceRadii[2], s).brake, 1.0f);
    for (float d : {0.0f, 0.25f, 0.8f}) {
        EXPECT_NEAR(pedalsFor(PedalZone::Forward, heightFor(PedalZone::Forward, d, s), s).depth, d, 1e-5f);
        EXPECT_NEAR(pedalsFor(PedalZone::Brake, heightFor(PedalZone::Brake, d, s), s).depth, d, 1e-5f);
    }
    for (PedalZone zz : {PedalZone::Forward, PedalZone::Neutral, PedalZone::Brake, PedalZone::Reverse})
        EXPECT_EQ(zoneAt(heightFor(zz, 0.5f, s), s), zz);
}

// ---- The whole gesture reader ---------------------------------------------------------------

/// A person at `scale` (1 = face radius 40 px at (320, 100)), right hand on the wheel at `wheelDeg`,
/// left hand at pedal height `pedalFaceR` face radii below the face.
MotionFrame person(double t, float wheelDeg, float pedalFaceR, float scale = 1.0f, bool mirrored = false) {
    MotionFrame m;
    m.timeS = t;
    BodyFrame body{320.0f * scale, 100.0f * scale, 40.0f * scale, mirrored};
    auto set = [&](PartId id, BodyPoint b, float radius) {
        PartEstimate& e = m[id];
        e.part = id;
        e.state = TrackState::Tracking;
        const BodyPoint px = body.toImage(b);
        e.x = px.x;
        e.y = px.y;
        e.radius = radius * scale;
        e.confidence = 1.0f;
    };
    set(PartId::Face, {0.0f, 0.0f}, 40.0f);
    set(PartId::RightHand, onWheel(wheelDeg), 18.0f);
    set(PartId::LeftHand, {-2.6f, pedalFaceR}, 18.0f);
    m[PartId::RightHand].shape = HandShape::Fist;
    m[PartId::LeftHand].shape = HandShape::Open;
    return m;
}

GestureSettings noSpeedLimit() {
    GestureSettings s;
    s.speedLimit.highSpeedLock = 1.0f;
    return s;
}

TEST(GestureControls, WheelAndZonesFromABody) {
    GestureControls g(noSpeedLimit());
    Controls c;
    for (int i = 0; i < 60; ++i) c = g.update(person(i * kDt, 61.0f, 2.3f), kDt, 0.0f);
    EXPECT_NEAR(c.steer, 0.5f, 0.01f);
    EXPECT_EQ(c.zone, PedalZone::Forward);
    EXPECT_GT(c.throttle, 0.5f);
    // Turn back through centre to full left (a real hand moves there, it does not teleport).
    for (int i = 60; i < 120; ++i) c = g.update(person(i * kDt, std::max(-120.0f, 61.0f - 6.0f * static_cast<float>(i - 60)), 4.7f), kDt, 0.0f);
    EXPECT_NEAR(c.steer, -1.0f, 0.01f);
    EXPECT_EQ(c.zone, PedalZone::Brake);
    EXPECT_TRUE(g.status().empty());
}

TEST(GestureControls, SameGestureTwiceAsFarGivesTheSameControls) {
    for (bool mirrored : {false, true}) {
        GestureSettings s = noSpeedLimit();
        s.mirrored = mirrored;
        GestureControls near(s), far(s);
        for (int i = 0; i < 150; ++i) {
            const double t = i * kDt;
            const float deg = 100.0f * static_cast<float>(std::sin(t));
            const float h = 3.8f + 1.8f * static_cast<float>(std::sin(0.7 * t));
            const Controls a = near.update(person(t, deg, h, 1.0f, mirrored), kDt, 0.0f);
            const Controls b = far.update(person(t, deg, h, 0.5f, mirrored), kDt, 0.0f);
            EXPECT_NEAR(a.steer, b.steer, 1e-4f) << "frame " << i;
            EXPECT_EQ(a.zone, b.zone) << "frame " << i;
            EXPECT_NEAR(a.throttle, b.throttle, 1e-4f);
        }
    }
}

TEST(GestureControls, SpeedSensitiveLockScalesTheWheel) {
    GestureControls g;  // default: the keyboard's lock, 0.45 at 108 km/h
    Controls c;
    for (int i = 0; i < 30; ++i) c = g.update(person(i * kDt, 120.0f, 3.7f), kDt, 40.0f);
    EXPECT_NEAR(c.steer, 0.45f, 0.01f);
}

TEST(GestureControls, LostSteeringHandHoldsThenCentresWithinOneSecond) {
    GestureControls g(noSpeedLimit());
    int i = 0;
    for (; i < 30; ++i) g.update(person(i * kDt, 61.0f, 3.7f), kDt, 0.0f);
    const float before = g.controls().steer;
    ASSERT_NEAR(before, 0.5f, 0.01f);
    const int lostAt = i;
    float atHoldEnd = 0.0f, atOneSecond = 1.0f;
    for (; i < lostAt + 45; ++i) {
        MotionFrame m = person(i * kDt, 61.0f, 3.7f);
        m[PartId::RightHand].state = TrackState::Occluded;
        const Controls c = g.update(m, kDt, 0.0f);
        const double lostFor = (i - lostAt + 1) * kDt;
        if (lostFor <= 0.25 - 1e-9) atHoldEnd = c.steer;
        if (std::fabs(lostFor - 1.0) < 0.5 * kDt) atOneSecond = c.steer;
        EXPECT_EQ(c.zone, PedalZone::Neutral);  // the pedal hand is fine
    }
    EXPECT_FLOAT_EQ(atHoldEnd, before);
    EXPECT_FLOAT_EQ(atOneSecond, 0.0f);
    EXPECT_EQ(g.status(), "right hand missing: steering centres");
    EXPECT_TRUE(g.view().rightMissing);
    // Back: no jump, the measured value blends in.
    float prev = g.controls().steer;
    for (int k = 0; k < 20; ++k, ++i) {
        const float s = g.update(person(i * kDt, 61.0f, 3.7f), kDt, 0.0f).steer;
        EXPECT_LT(std::fabs(s - prev), 0.2f) << "jump on return at frame " << k;
        prev = s;
    }
    EXPECT_NEAR(prev, 0.5f, 0.01f);
}

TEST(GestureControls, LostPedalHandGoesNeutralThenBrakes) {
    GestureControls g(noSpeedLimit());
    int i = 0;
    for (; i < 30; ++i) g.update(person(i * kDt, 0.0f, 2.3f), kDt, 0.0f);
    ASSERT_EQ(g.controls().zone, PedalZone::Forward);
    const int lostAt = i;
    for (; i < lostAt + 30; ++i) {
        MotionFrame m = person(i * kDt, 0.0f, 2.3f);
        m[PartId::LeftHand].state = TrackState::Lost;
        const Controls c = g.update(m, kDt, 0.0f);
        const double lostFor = (i - lostAt + 1) * kDt;
        EXPECT_EQ(c.zone, lostFor < 0.5 - 1e-9 ? PedalZone::Neutral : PedalZone::Brake) << lostFor;
    }
    EXPECT_EQ(g.status(), "left hand missing: braking");
    EXPECT_EQ(g.update(person(i * kDt, 0.0f, 2.3f), kDt, 0.0f).zone, PedalZone::Forward);
}

TEST(GestureControls, NoFaceMeansNoControl) {
    GestureControls g(noSpeedLimit());
    Controls c;
    for (int i = 0; i < 30; ++i) {
        MotionFrame m = person(i * kDt, 90.0f, 2.3f);
        m[PartId::Face].state = TrackState::Lost;
        c = g.update(m, kDt, 0.0f);
    }
    EXPECT_EQ(c.steer, 0.0f);
    EXPECT_EQ(c.zone, PedalZone::Brake);
    EXPECT_FALSE(g.view().hasBody);
}

TEST(GestureControls, NaNPositionsNeverReachTheControls) {
    GestureControls g;
    MotionFrame m = person(0.0, 30.0f, 4.0f);
    m[PartId::RightHand].x = std::nanf("");
    m[PartId::Face].radius = std::numeric_limits<float>::infinity();
    const Controls c = g.update(m, std::nan(""), std::nanf(""));
    EXPECT_TRUE(isValid(c));
}

TEST(HandButtons, OpenToFistIsAPressAndBindsAnAction) {
    HandButtonBindings b;
    b.leftFist = GameAction::Camera;
    b.rightOpen = GameAction::Reset;
    HandButtons buttons(b);
    MotionFrame m = person(0.0, 0.0f, 3.7f);
    buttons.update(m);
    EXPECT_TRUE(buttons.events().empty());  // the first shape seen is no event
    m[PartId::LeftHand].shape = HandShape::Fist;
    m[PartId::LeftHand].state = TrackState::Occluded;
    buttons.update(m);
    EXPECT_TRUE(buttons.events().empty());  // not measured: no event
    m[PartId::LeftHand].state = TrackState::Tracking;
    buttons.update(m);
    ASSERT_EQ(buttons.events().size(), 1u);
    EXPECT_EQ(buttons.events()[0].hand, PartId::LeftHand);
    EXPECT_TRUE(buttons.events()[0].pressed);
    EXPECT_EQ(buttons.events()[0].action, GameAction::Camera);
    m[PartId::RightHand].shape = HandShape::Open;
    buttons.update(m);
    ASSERT_EQ(buttons.events().size(), 1u);
    EXPECT_FALSE(buttons.events()[0].pressed);
    EXPECT_EQ(buttons.events()[0].action, GameAction::Reset);
    m[PartId::RightHand].shape = HandShape::Unknown;
    buttons.update(m);
    EXPECT_TRUE(buttons.events().empty());
}

}  // namespace
}  // namespace hd
