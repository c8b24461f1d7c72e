#pragma once
// CarSettings: the car as plain data, with in-class defaults for a ~1250 kg front-wheel-drive compact
// (VW Golf class: 1.5 l turbo petrol, 96 kW, 200 N m, 6-speed automatic, 205/55 R16 tyres).
//
// The real car's figures, and what these defaults give (tests/sim/PhysicsSanityTest.cpp holds each):
//   0-100 km/h         ~9.1 s                         model 9.27 s   (test: 9.1 s +-10 %)
//   top speed          ~205 km/h                      model 204 km/h (test: 190-215 km/h)
//   100-0 km/h, ABS    ~37 m (Golf 8; class 35-37 m)  model 36.2 m   (test: 34-38 m; dry asphalt mu 1.1, Surface.h)
//   turning circle     11.1 m kerb to kerb (Golf Mk7) model 10.45 m  (test: 10-11.5 m)
// Runtime state lives in Car; this struct never changes while driving.

#include <numbers>
#include <vector>

namespace hd {

/// One point of the full-load engine torque curve.
struct TorquePoint {
    float rpm = 0.0f;      ///< engine speed, rev/min
    float torqueNm = 0.0f; ///< full-throttle torque at the crankshaft, N m
};

struct CarSettings {
    // --- Body -----------------------------------------------------------------------------------
    float massKg = 1250.0f;           ///< kerb mass with driver, kg
    float wheelbaseM = 2.62f;         ///< front to rear axle, m
    float trackWidthM = 1.54f;        ///< left to right wheel centre, m (front and rear)
    float frontWeightFraction = 0.6f; ///< static load on the front axle, 0..1 (front engine, FWD)
    float cogHeightM = 0.55f;         ///< centre of mass above the ground at rest, m
    float bodyLengthM = 4.26f;        ///< collision box length, m
    float bodyWidthM = 1.79f;         ///< collision box width, m
    float bodyGroundClearanceM = 0.15f; ///< underside of the collision box above the ground at rest, m; the box is
                                        ///< centred on the centre of mass, so it is 2*(cogHeightM - this) tall

    // --- Wheels, tyres, suspension ---------------------------------------------------------------
    float wheelRadiusM = 0.316f;      ///< 205/55 R16
    float suspensionRestM = 0.40f;    ///< spring length at zero load (the ray from hard point to wheel centre), m
    float suspensionTravelM = 0.25f;  ///< Bullet clamps the spring length to rest +- this, m (bump stop ~0.14 m above static)
    float springHz = 1.5f;            ///< ride frequency of one corner, Hz (comfort-oriented compact: 1.2-1.6)
    float damperRatioCompression = 0.35f; ///< damping ratio in bump, fraction of critical
    float damperRatioRebound = 0.6f;      ///< damping ratio in rebound, fraction of critical
    float rollInfluence = 0.25f;      ///< Bullet's lateral-force lever fraction; < 1 stands in for anti-roll bars
    float maxSuspensionForceN = 40000.0f; ///< per wheel, N (Bullet clamps above this)

    // --- Steering ------------------------------------------------------------------------------
    float steerLockRad = 35.0f * std::numbers::pi_v<float> / 180.0f; ///< 35 deg: single-track equivalent angle at full lock (inner wheel ~41 deg, outer ~30 deg)
    float steerRatePerS = 3.0f;       ///< fastest change of the steer input, full range units/s (lock to centre in 1/3 s)

    // --- Engine and gearbox ---------------------------------------------------------------------
    std::vector<TorquePoint> torqueCurve{
        {800.0f, 110.0f},  {1400.0f, 200.0f}, {4000.0f, 200.0f}, {5000.0f, 183.0f},
        {6000.0f, 153.0f}, {6400.0f, 140.0f}, {6500.0f, 0.0f}};  ///< full load; 96 kW from 5000 to 6000 rpm
    float idleRpm = 800.0f;           ///< rev/min
    float launchRpm = 2200.0f;        ///< torque-converter stall speed at full throttle, rev/min
    float redlineRpm = 6400.0f;       ///< rev limiter, rev/min
    std::vector<float> gearRatios{3.46f, 2.05f, 1.30f, 0.97f, 0.78f, 0.64f};  ///< forward gears 1..6
    float reverseRatio = 3.20f;
    float finalDrive = 3.65f;
    float drivetrainEfficiency = 0.9f; ///< crank to contact patch, 0..1
    float engineInertiaKgM2 = 0.2f;   ///< crankshaft, dual-mass flywheel and clutches, kg m^2
    float wheelInertiaKgM2 = 0.9f;    ///< one wheel with tyre and disc, kg m^2
    float upshiftRpmFull = 6100.0f;   ///< upshift point at full throttle, rev/min
    float upshiftRpmLight = 2300.0f;  ///< upshift point at light throttle, rev/min
    float downshiftRpmFull = 3600.0f; ///< downshift point at full throttle (kick-down), rev/min
    float downshiftRpmLight = 1300.0f;///< downshift point at zero throttle, rev/min
    float minShiftIntervalS = 0.6f;   ///< the gearbox does not shift again sooner, s
    float shiftTimeS = 0.2f;          ///< torque interruption per shift, s
    float engineBrakeNm = 25.0f;      ///< drag torque with the throttle closed above idle, N m
    float reverseSpeedCapMps = 20.0f / 3.6f; ///< 20 km/h

    // --- Brakes -----------------------------------------------------------------------------------
    float maxBrakeForceN = 18000.0f;  ///< total disc-brake force at the contact patches at full pedal, N; enough that
                                      ///< the front pair alone (brakeFrontFraction of it) exceeds the front tyres' grip
                                      ///< under a ~1 g stop (weight transferred forwards), so ABS limits every wheel
    float brakeFrontFraction = 0.65f; ///< brake balance, front share
    float absSlipMargin = 0.97f;      ///< ABS and traction control keep each tyre's force below this share of mu*N

    // --- Resistance -----------------------------------------------------------------------------
    float dragCoefficient = 0.30f;    ///< Cd
    float frontalAreaM2 = 2.2f;       ///< A, m^2
    float airDensity = 1.225f;        ///< kg/m^3, sea level 15 C
};

}  // namespace hd
