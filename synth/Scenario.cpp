#include "synth/Scenario.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>

namespace hd::synth {

// ---------------------------------------------------------------------------------------------
// Keyframes: piecewise smoothstep between (time, value) keys. Smoothstep gives zero velocity at
// every key, so holds and reversals look like a person's motion rather than a robot's.
// ---------------------------------------------------------------------------------------------
namespace {

template <typename T>
class Keys {
public:
    Keys& add(double t, T v) {
        keys_.push_back({t, v});
        return *this;
    }
    /// Holds the last value for `dt` seconds.
    Keys& hold(double dt) { return add(keys_.back().t + dt, keys_.back().v); }
    /// Moves to `v` over `dt` seconds.
    Keys& to(double dt, T v) { return add(keys_.back().t + dt, v); }
    T at(double t) const {
        if (t <= keys_.front().t) return keys_.front().v;
        for (std::size_t i = 1; i < keys_.size(); ++i) {
            if (t <= keys_[i].t) {
                const double span = keys_[i].t - keys_[i - 1].t;
                double u = span > 0.0 ? (t - keys_[i - 1].t) / span : 1.0;
                u = u * u * (3.0 - 2.0 * u);
                return keys_[i - 1].v * (1.0 - u) + keys_[i].v * u;
            }
        }
        return keys_.back().v;
    }
    double end() const { return keys_.back().t; }

private:
    struct Key {
        double t;
        T v;
    };
    std::vector<Key> keys_;
};

using P = cv::Point2d;

/// Small idle sway so no scenario is ever perfectly still (trackers must not rely on that).
P sway(double t, double phase, double amp) {
    return {amp * std::sin(1.3 * t + phase), amp * 0.7 * std::sin(0.9 * t + 2.0 * phase)};
}

Pose restPose(const BodyLayout& b, double t) {
    Pose p;
    p.palm[kRight] = steeringPalm(b, 0.0) + sway(t, 0.0, 0.004);
    p.palm[kLeft] = b.leftRest + sway(t, 1.7, 0.004);
    p.openness = {0.0, 1.0};  // right hand grips the wheel, left (pedal) hand open
    return p;
}

// ---------------------------------------------------------------------------------------------
// Scripts
// ---------------------------------------------------------------------------------------------

std::function<Pose(double)> steering(const BodyLayout& b) {
    // Wheel angle through the full +-180 degrees and back, with holds at the extremes.
    Keys<double> angle;
    angle.add(0.0, 0.0).hold(0.5).to(1.5, 90.0).to(1.0, 180.0).hold(0.5).to(2.5, -180.0).hold(0.5).to(1.5, 0.0).hold(0.5);
    return [b, angle](double t) {
        Pose p = restPose(b, t);
        p.palm[kRight] = steeringPalm(b, angle.at(t));
        return p;
    };
}

std::function<Pose(double)> pedals(const BodyLayout& b) {
    // Left hand through raised / neutral / brake / lowered and back, holding each zone ~1 s.
    const auto& y = b.pedalY;
    Keys<double> h;
    h.add(0.0, y[1]).hold(0.8).to(0.6, y[0]).hold(1.0).to(0.7, y[1]).hold(0.8).to(0.6, y[2]).hold(1.0).to(0.6, y[3])
        .hold(1.0).to(0.7, y[2]).hold(0.5).to(0.8, y[0]).hold(0.6).to(0.6, y[1]).hold(0.5);
    Keys<double> steer;
    steer.add(0.0, 0.0).to(3.0, 25.0).to(3.0, -25.0).to(h.end() - 6.0, 0.0);
    return [b, h, steer](double t) {
        Pose p = restPose(b, t);
        p.palm[kRight] = steeringPalm(b, steer.at(t));
        p.palm[kLeft] = {b.leftRest.x + 0.004 * std::sin(1.1 * t), h.at(t)};
        return p;
    };
}

std::function<Pose(double)> shapes(const BodyLayout& b) {
    // Both hands alternate open <-> fist with 0.25 s transitions, out of phase with each other.
    Keys<double> right, left;
    right.add(0.0, 1.0).hold(1.0).to(0.25, 0.0).hold(1.2).to(0.25, 1.0).hold(1.0).to(0.25, 0.0).hold(0.8).to(0.25, 1.0)
        .hold(1.3).to(0.25, 0.0).hold(1.0).to(0.25, 1.0).hold(0.9);
    left.add(0.0, 0.0).hold(1.6).to(0.25, 1.0).hold(1.1).to(0.25, 0.0).hold(1.4).to(0.25, 1.0).hold(0.9).to(0.25, 0.0)
        .hold(1.0).to(0.25, 1.0).hold(0.9).to(0.25, 0.0).hold(0.3);
    const double end = std::max(right.end(), left.end());
    return [b, right, left, end](double t) {
        Pose p = restPose(b, t);
        p.palm[kRight] = steeringPalm(b, 20.0 * std::sin(2.0 * std::numbers::pi * t / end)) + sway(t, 0.3, 0.006);
        p.palm[kLeft] = b.leftRest + P(0.0, -0.06) + sway(t, 2.1, 0.008);
        p.openness = {right.at(t), left.at(t)};
        return p;
    };
}

std::function<Pose(double)> headRoll(const BodyLayout& b) {
    Keys<double> roll;
    roll.add(0.0, 0.0).hold(0.5).to(1.2, 25.0).hold(0.6).to(2.0, -25.0).hold(0.6).to(1.0, 10.0).to(1.0, -35.0).hold(0.4)
        .to(1.4, 0.0).hold(0.5);
    return [b, roll](double t) {
        Pose p = restPose(b, t);
        p.headRollDeg = roll.at(t);
        return p;
    };
}

std::function<Pose(double)> depth(const BodyLayout& b) {
    // Leaning towards and away from the camera, with the hands also pushed forward / pulled back.
    Keys<double> scale, hands;
    scale.add(0.0, 1.0).hold(0.5).to(1.8, 1.22).hold(0.6).to(2.4, 0.82).hold(0.6).to(1.5, 1.0).hold(0.6);
    hands.add(0.0, 1.0).hold(1.0).to(1.2, 1.25).hold(0.6).to(1.8, 0.85).hold(0.6).to(1.6, 1.0).hold(1.2);
    return [b, scale, hands](double t) {
        Pose p = restPose(b, t);
        p.scale = scale.at(t);
        p.handScale = {hands.at(t), hands.at(t)};
        return p;
    };
}

std::function<Pose(double)> crossHands(const BodyLayout& b) {
    // Fig. 7 (1-a): the hands pass across each other at chest height and come back; the first
    // time the right hand is in front, the second time the left.
    const P r0 = steeringPalm(b, 0.0), l0 = b.leftRest;
    const P rX(0.20, 0.73), lX(-0.20, 0.76);
    Keys<P> r, l;
    r.add(0.0, r0).hold(0.8).to(1.6, rX).hold(0.8).to(1.6, r0).hold(0.8).to(1.6, rX).hold(0.8).to(1.6, r0).hold(0.6);
    l.add(0.0, l0).hold(0.8).to(1.6, lX).hold(0.8).to(1.6, l0).hold(0.8).to(1.6, lX).hold(0.8).to(1.6, l0).hold(0.6);
    const double half = 0.8 + 1.6 + 0.8 + 1.6 + 0.4;
    return [b, r, l, half](double t) {
        Pose p = restPose(b, t);
        p.palm = {r.at(t), l.at(t)};
        p.openness = {1.0, 1.0};
        p.rightArmInFront = t < half;
        return p;
    };
}

std::function<Pose(double)> crossArms(const BodyLayout& b) {
    // Fig. 7 (1-b): the forearms cross in an X (elbows low at the sides, each hand high on the
    // other side). The hands move one after the other so they never meet; the forearms overlap.
    // First the right hand goes over and the left arm crosses in front of it, then the reverse.
    const P r0 = steeringPalm(b, 0.0), l0 = b.leftRest;
    const P rX(0.20, 0.58), lX(-0.20, 0.62);
    Keys<P> r, l;
    r.add(0.0, r0).hold(0.8).to(1.2, rX).hold(3.4).to(1.2, r0);                       // cycle 1: 0 .. 6.6 s
    l.add(0.0, l0).hold(2.0).to(1.2, lX).hold(1.0).to(1.2, l0).hold(1.2);
    r.hold(2.0).to(1.2, rX).hold(1.0).to(1.2, r0).hold(1.2 + 0.4);                     // cycle 2: 6.6 .. 13.6 s
    l.hold(0.8).to(1.2, lX).hold(3.4).to(1.2, l0).hold(0.4);
    return [b, r, l](double t) {
        Pose p = restPose(b, t);
        p.palm = {r.at(t), l.at(t)};
        p.openness = {0.0, 0.0};
        p.rightArmInFront = t >= 6.6;  // the arm that moves second crosses in front
        return p;
    };
}

std::function<Pose(double)> handsOnArms(const BodyLayout& b) {
    // Fig. 7 (2-a): one forearm is held across the body and the other hand is laid onto its
    // middle, held, and taken back; first the right hand onto the left forearm, then the left
    // hand onto the right forearm.
    const P rRest = steeringPalm(b, 0.0), lRest = b.leftRest;
    const P lAcross(-0.04, 0.84), rAcross(0.04, 0.84);
    const double phase = 6.2;
    Keys<P> r, l;
    l.add(0.0, lRest).hold(0.6).to(1.0, lAcross).hold(3.6).to(1.0, lRest).hold(phase);
    r.add(0.0, rRest).hold(phase + 0.6).to(1.0, rAcross).hold(3.6).to(1.0, rRest).hold(0.4);
    auto ss = [](double u) {
        u = std::clamp(u, 0.0, 1.0);
        return u * u * (3.0 - 2.0 * u);
    };
    // Fraction of the way from rest onto the other forearm: up over 1.2 s, held 1.2 s, back 1.2 s.
    auto onto = [ss](double t, double t0) {
        if (t < t0 + 1.2) return ss((t - t0) / 1.2);
        if (t < t0 + 2.4) return 1.0;
        return 1.0 - ss((t - t0 - 2.4) / 1.2);
    };
    return [b, r, l, onto, phase](double t) {
        Pose p = restPose(b, t);
        p.palm = {r.at(t), l.at(t)};
        p.openness = {1.0, 1.0};
        if (t < phase) {
            const double u = onto(t, 1.6);
            const ArmPose left = poseArm(b, kLeft, p.palm[kLeft], 1.0);
            p.palm[kRight] = p.palm[kRight] * (1.0 - u) + ((left.elbow + left.wrist) * 0.5) * u;
            p.rightArmInFront = true;
        } else {
            const double u = onto(t, phase + 1.6);
            const ArmPose right = poseArm(b, kRight, p.palm[kRight], 1.0);
            p.palm[kLeft] = p.palm[kLeft] * (1.0 - u) + ((right.elbow + right.wrist) * 0.5) * u;
            p.rightArmInFront = false;
        }
        return p;
    };
}

std::function<Pose(double)> handsOverFace(const BodyLayout& b) {
    // Fig. 7 (2-b): the right hand covers the face, then the left, then both; hands held over
    // the face come nearer the camera and look bigger, as they do in a real video.
    const P rRest = steeringPalm(b, 0.0), lRest = b.leftRest;
    const P face = b.faceCentre;
    const P rBoth = face + P(-0.035, 0.01), lBoth = face + P(0.035, 0.01);
    Keys<P> r, l;
    Keys<double> rs, ls;
    // Three phases of 4.2 s after 0.8 s of rest: right hand, left hand, both hands.
    r.add(0.0, rRest).hold(0.8).to(1.3, face).hold(1.0).to(1.3, rRest).hold(0.6).hold(4.2).to(1.3, rBoth).hold(1.0)
        .to(1.3, rRest).hold(0.6);
    l.add(0.0, lRest).hold(5.0).to(1.3, face).hold(1.0).to(1.3, lRest).hold(0.6).to(1.3, lBoth).hold(1.0).to(1.3, lRest)
        .hold(0.6);
    rs.add(0.0, 1.0).hold(0.8).to(1.3, 1.3).hold(1.0).to(1.3, 1.0).hold(0.6).hold(4.2).to(1.3, 1.25).hold(1.0).to(1.3, 1.0)
        .hold(0.6);
    ls.add(0.0, 1.0).hold(5.0).to(1.3, 1.3).hold(1.0).to(1.3, 1.0).hold(0.6).to(1.3, 1.25).hold(1.0).to(1.3, 1.0).hold(0.6);
    return [b, r, l, rs, ls](double t) {
        Pose p = restPose(b, t);
        p.palm = {r.at(t), l.at(t)};
        p.handScale = {rs.at(t), ls.at(t)};
        p.openness = {1.0, 1.0};
        p.rightArmInFront = true;
        return p;
    };
}

std::function<Pose(double)> drive(const BodyLayout& b, std::uint64_t seed, double duration) {
    // A long natural mix, randomised from the seed: steering sweeps of varying size, the pedal
    // hand changing zone every few seconds, occasional shape changes, a little head roll and lean.
    cv::RNG rng(seed * 7919u + 17u);
    Keys<double> steer, pedal, roll, scale, openR, openL;
    steer.add(0.0, 0.0);
    while (steer.end() < duration) {
        const double big = rng.uniform(0.0, 1.0) < 0.25 ? 170.0 : 80.0;
        steer.to(rng.uniform(0.8, 2.2), rng.uniform(-big, big)).hold(rng.uniform(0.2, 1.2));
    }
    pedal.add(0.0, b.pedalY[1]).hold(1.0);
    while (pedal.end() < duration) {
        const int zone = rng.uniform(0, 4);
        pedal.to(rng.uniform(0.5, 0.9), b.pedalY[static_cast<std::size_t>(zone)]).hold(rng.uniform(1.5, 4.0));
    }
    roll.add(0.0, 0.0);
    while (roll.end() < duration) roll.to(rng.uniform(1.5, 4.0), rng.uniform(-12.0, 12.0));
    scale.add(0.0, 1.0);
    while (scale.end() < duration) scale.to(rng.uniform(3.0, 6.0), rng.uniform(0.92, 1.1));
    auto shapeTrack = [&](Keys<double>& k, double start) {
        k.add(0.0, start);
        double v = start;
        while (k.end() < duration) {
            k.hold(rng.uniform(2.0, 6.0));
            v = 1.0 - v;
            k.to(0.25, v);
        }
    };
    shapeTrack(openR, 0.0);
    shapeTrack(openL, 1.0);
    return [b, steer, pedal, roll, scale, openR, openL](double t) {
        Pose p = restPose(b, t);
        p.palm[kRight] = steeringPalm(b, steer.at(t));
        p.palm[kLeft] = {b.leftRest.x + 0.006 * std::sin(0.8 * t), pedal.at(t)};
        p.headRollDeg = roll.at(t);
        p.scale = scale.at(t);
        p.openness = {openR.at(t), openL.at(t)};
        return p;
    };
}

double scriptLength(const std::string& name) {
    if (name == "drive") return 60.0;
    if (name == "cross_hands") return 2.0 * (0.8 + 1.6 + 0.8 + 1.6) + 0.6;
    if (name == "cross_arms") return 2.0 * 6.6 + 0.4;
    if (name == "hands_on_arms") return 2.0 * 6.2 + 0.4;
    if (name == "hands_over_face") return 0.8 + 3.0 * (1.3 + 1.0 + 1.3 + 0.6);
    return 0.0;
}

}  // namespace

const std::vector<std::string>& Scenario::names() {
    static const std::vector<std::string> kNames = {"steering",   "pedals",     "shapes",        "head_roll",       "depth",
                                                    "cross_hands", "cross_arms", "hands_on_arms", "hands_over_face", "drive"};
    return kNames;
}

std::expected<Scenario, std::string> Scenario::make(const std::string& name, std::uint64_t seed, const BodyLayout& body) {
    Scenario s;
    s.name_ = name;
    s.body_ = body;
    const BodyLayout& b = s.body_;
    const double fixed = scriptLength(name);
    if (name == "steering") s.script_ = steering(b), s.durationS_ = 8.5;
    else if (name == "pedals") s.script_ = pedals(b), s.durationS_ = 10.8;
    else if (name == "shapes") s.script_ = shapes(b), s.durationS_ = 8.7;
    else if (name == "head_roll") s.script_ = headRoll(b), s.durationS_ = 9.2;
    else if (name == "depth") s.script_ = depth(b), s.durationS_ = 8.0;
    else if (name == "cross_hands") s.script_ = crossHands(b), s.durationS_ = fixed;
    else if (name == "cross_arms") s.script_ = crossArms(b), s.durationS_ = fixed;
    else if (name == "hands_on_arms") s.script_ = handsOnArms(b), s.durationS_ = fixed;
    else if (name == "hands_over_face") s.script_ = handsOverFace(b), s.durationS_ = fixed;
    else if (name == "drive") s.script_ = drive(b, seed, fixed), s.durationS_ = fixed;
    else {
        std::string list;
        for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
        return std::unexpected("unknown scenario '" + name + "', expected one of: " + list);
    }
    return s;
}

Scenario Scenario::perform(std::function<DriverCommand(double)> commands, double durationS, const BodyLayout& body) {
    Scenario s;
    s.name_ = "perform";
    s.body_ = body;
    s.durationS_ = durationS;
    const BodyLayout& b = s.body_;
    s.script_ = [b, commands = std::move(commands)](double t) {
        const DriverCommand c = commands(t);
        Pose p = restPose(b, t);
        p.palm[kRight] = steeringPalm(b, c.wheelAngleDeg) + sway(t, 0.0, 0.003);
        p.palm[kLeft] = {b.leftRest.x + 0.005 * std::sin(0.8 * t), c.pedalHandY};
        p.openness = {c.rightOpenness, c.leftOpenness};
        return p;
    };
    return s;
}

Pose Scenario::at(double t) const {
    if (durationS_ > 0.0) t = std::fmod(std::max(0.0, t), durationS_);
    Pose p = script_(t);
    if (body_.armReach > 0.0)
        for (double& s : p.handScale) s *= 1.0 + BodyLayout::reachHandGrowth * body_.armReach;
    return p;
}

}  // namespace hd::synth
