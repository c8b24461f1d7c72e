#include "synth/SyntheticDriver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hd::synth {
namespace {

SynthConfig smallConfig(const std::string& scenario, std::uint64_t seed = 3) {
    SynthConfig c;
    c.scenario = scenario;
    c.width = 320;
    c.height = 240;
    c.seed = seed;
    return c;
}

bool sameTruth(const MotionFrame& a, const MotionFrame& b) {
    if (a.frameIndex != b.frameIndex || a.timeS != b.timeS) return false;
    for (PartId id : kAllParts) {
        const PartEstimate &p = a[id], &q = b[id];
        if (p.x != q.x || p.y != q.y || p.z != q.z || p.radius != q.radius || p.state != q.state || p.shape != q.shape ||
            p.rollDeg != q.rollDeg)
            return false;
    }
    return true;
}

TEST(SyntheticDriver, SameSeedGivesIdenticalFramesAndTruth) {
    SynthConfig c = smallConfig("drive", 11);
    c.background = Background::Cluttered;
    c.noiseSigma = 4.0;
    c.frames = 40;
    SyntheticDriver a(c), b(c);
    ASSERT_TRUE(a.ok()) << a.error();
    cv::Mat fa, fb;
    MotionFrame ta, tb;
    int frames = 0;
    while (a.next(fa, ta)) {
        ASSERT_TRUE(b.next(fb, tb));
        ASSERT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0) << "frame " << frames;
        ASSERT_TRUE(sameTruth(ta, tb)) << "frame " << frames;
        ++frames;
    }
    EXPECT_EQ(frames, 40);
    EXPECT_FALSE(b.next(fb, tb));
}

TEST(SyntheticDriver, RandomAccessMatchesSequential) {
    SynthConfig c = smallConfig("steering");
    c.frames = 30;
    SyntheticDriver seq(c), ra(c);
    cv::Mat f, g;
    MotionFrame t, u;
    for (int i = 0; i < 30; ++i) ASSERT_TRUE(seq.next(f, t));
    ASSERT_TRUE(ra.render(29, g, u));
    EXPECT_EQ(cv::norm(f, g, cv::NORM_INF), 0.0);
    EXPECT_TRUE(sameTruth(t, u));
}

TEST(SyntheticDriver, DifferentSeedsGiveDifferentClutter) {
    SynthConfig c = smallConfig("steering", 1);
    c.background = Background::Cluttered;
    SynthConfig d = c;
    d.seed = 2;
    SyntheticDriver a(c), b(d);
    cv::Mat fa, fb;
    MotionFrame t;
    ASSERT_TRUE(a.next(fa, t));
    ASSERT_TRUE(b.next(fb, t));
    EXPECT_GT(cv::norm(fa, fb, cv::NORM_L1), 0.0);
}

TEST(SyntheticDriver, FramesHaveTheConfiguredSizeAndType) {
    for (auto [w, h] : {std::pair{160, 120}, std::pair{640, 480}, std::pair{1280, 720}}) {
        SynthConfig c = smallConfig("cross_hands");
        c.width = w;
        c.height = h;
        SyntheticDriver d(c);
        cv::Mat f;
        MotionFrame t;
        ASSERT_TRUE(d.next(f, t)) << d.error();
        EXPECT_EQ(f.cols, w);
        EXPECT_EQ(f.rows, h);
        EXPECT_EQ(f.type(), CV_8UC3);
        // Geometry scales with the frame: the face sits at the same relative place.
        EXPECT_NEAR(double(t[PartId::Face].x) / w, 0.5, 1e-3);
        EXPECT_NEAR(double(t[PartId::Face].radius) / h, 0.094, 0.01);
    }
}

TEST(SyntheticDriver, VariedPersonsDifferAndTheirTruthStillLiesOnSkin) {
    std::vector<float> faceRadius, faceX;
    for (std::uint64_t seed : {1, 2, 3, 4}) {
        SynthConfig c = smallConfig("drive", seed);
        c.varyPerson = true;
        c.frames = 30;
        SyntheticDriver d(c);
        ASSERT_TRUE(d.ok()) << d.error();
        cv::Mat f;
        MotionFrame t;
        while (d.next(f, t))
            for (PartId id : kAllParts)
                if (t[id].state == TrackState::Tracking) {
                    const std::uint8_t l = d.lastLayers().at<std::uint8_t>(cvRound(t[id].y), cvRound(t[id].x));
                    EXPECT_TRUE(layer::isSkin(l)) << "seed " << seed << " frame " << t.frameIndex << " " << toString(id);
                }
        ASSERT_TRUE(d.render(0, f, t));
        faceRadius.push_back(t[PartId::Face].radius);
        faceX.push_back(t[PartId::Face].x);
    }
    EXPECT_GT(*std::max_element(faceRadius.begin(), faceRadius.end()) - *std::min_element(faceRadius.begin(), faceRadius.end()), 0.5f);
    EXPECT_GT(*std::max_element(faceX.begin(), faceX.end()) - *std::min_element(faceX.begin(), faceX.end()), 1.0f);
}

TEST(SyntheticDriver, RightHandIsOnTheImageLeft) {
    SyntheticDriver d(smallConfig("pedals"));
    cv::Mat f;
    MotionFrame t;
    ASSERT_TRUE(d.next(f, t));
    EXPECT_LT(t[PartId::RightHand].x, 160.0f);
    EXPECT_GT(t[PartId::LeftHand].x, 160.0f);
}

TEST(SyntheticDriver, TruthPointsLieOnSkinPixels) {
    // The palm and face centres are drawn in the skin tone (before blur and noise), and the
    // rendered colour there is the configured skin tone, whatever the background.
    for (const char* scenario : {"steering", "shapes", "depth", "drive"}) {
        SynthConfig c = smallConfig(scenario);
        c.background = Background::Cluttered;
        c.skin = "tan";
        c.frames = 60;
        SyntheticDriver d(c);
        cv::Mat f;
        MotionFrame t;
        while (d.next(f, t)) {
            for (PartId id : kAllParts) {
                const PartEstimate& p = t[id];
                if (p.state != TrackState::Tracking) continue;
                const cv::Point c0(cvRound(p.x), cvRound(p.y));
                const std::uint8_t l = d.lastLayers().at<std::uint8_t>(c0);
                EXPECT_TRUE(layer::isSkin(l)) << scenario << " frame " << t.frameIndex << " part " << toString(id)
                                              << " layer " << int(l);
                const cv::Vec3b px = f.at<cv::Vec3b>(c0);
                // The skin tone itself, or its shade (the nose sits at the face centre).
                const cv::Vec3d tan(95, 133, 196);
                const double err = std::min(cv::norm(cv::Vec3d(px) - tan), cv::norm(cv::Vec3d(px) - 0.78 * tan));
                EXPECT_LT(err, 30.0)
                    << scenario << " frame " << t.frameIndex << " part " << toString(id);
            }
        }
    }
}

int countValue(const cv::Mat& layers, std::uint8_t v) { return cv::countNonZero(layers == v); }

TEST(SyntheticDriver, SleevesUncoverMoreArmAsTheyShorten) {
    // Long is the original drawing (no bare upper arm); elbow, short and none show more and more
    // skin-coloured upper arm and less sleeve. The truth does not depend on the sleeve.
    std::array<int, 4> bare{}, sleeve{};
    MotionFrame longTruth;
    for (Sleeve s : {Sleeve::Long, Sleeve::Elbow, Sleeve::Short, Sleeve::None}) {
        SynthConfig c = smallConfig("steering");
        c.sleeve = s;
        SyntheticDriver d(c);
        ASSERT_TRUE(d.ok()) << d.error();
        cv::Mat f;
        MotionFrame t;
        ASSERT_TRUE(d.render(10, f, t));
        if (s == Sleeve::Long) longTruth = t;
        else EXPECT_TRUE(sameTruth(t, longTruth)) << toString(s);
        const auto i = static_cast<std::size_t>(s);
        for (std::uint8_t base : {layer::kRightArm, layer::kLeftArm}) {
            bare[i] += countValue(d.lastLayers(), base + layer::kUpperArm) + countValue(d.lastLayers(), base + layer::kUpperArmShade);
            sleeve[i] += countValue(d.lastLayers(), base + layer::kSleeve);
            EXPECT_TRUE(layer::isSkin(base + layer::kUpperArm));
            EXPECT_TRUE(layer::isSkin(base + layer::kUpperArmShade));
        }
    }
    EXPECT_EQ(bare[0], 0);
    EXPECT_GT(bare[1], 0);
    EXPECT_GT(bare[2], bare[1]);
    EXPECT_GT(bare[3], bare[2]);
    EXPECT_GT(sleeve[0], sleeve[1]);
    EXPECT_GT(sleeve[1], sleeve[2]);
    EXPECT_EQ(sleeve[3], 0);
}

TEST(SyntheticDriver, BareArmsKeepTheTruthOnSkinAndTheRenderedSkinTone) {
    SynthConfig c = smallConfig("drive");
    c.sleeve = Sleeve::None;
    c.skin = "tan";
    c.frames = 60;
    SyntheticDriver d(c);
    ASSERT_TRUE(d.ok()) << d.error();
    cv::Mat f;
    MotionFrame t;
    while (d.next(f, t)) {
        for (PartId id : kAllParts) {
            const PartEstimate& p = t[id];
            if (p.state != TrackState::Tracking) continue;
            EXPECT_TRUE(layer::isSkin(d.lastLayers().at<std::uint8_t>(cv::Point(cvRound(p.x), cvRound(p.y)))))
                << "frame " << t.frameIndex << " part " << toString(id);
        }
        // Bare upper arms are drawn in the skin tone.
        const cv::Mat upper = d.lastLayers() == layer::kRightArm + layer::kUpperArm;
        if (cv::countNonZero(upper) > 50) {
            const cv::Scalar mean = cv::mean(f, upper);
            EXPECT_LT(cv::norm(cv::Vec3d(mean[0], mean[1], mean[2]) - cv::Vec3d(95, 133, 196)), 30.0) << "frame " << t.frameIndex;
        }
    }
    EXPECT_FALSE(parseSleeve("rolled"));
    EXPECT_EQ(*parseSleeve("short"), Sleeve::Short);
}

TEST(SyntheticDriver, FaceHeightScalesThePersonAndTheTruth) {
    // The face's ellipse (and so the truth's radius) is the asked share of the frame height; the
    // whole person scales with it, in frame, and the truth still lies on skin.
    SynthConfig base = smallConfig("steering");
    SyntheticDriver d0(base);
    cv::Mat f;
    MotionFrame t0;
    ASSERT_TRUE(d0.render(0, f, t0));
    double prevHand = 0.0;
    for (double share : {0.08, 0.10, 0.21, 0.30, 0.35}) {
        SynthConfig c = base;
        c.faceHeightShare = share;
        SyntheticDriver d(c);
        ASSERT_TRUE(d.ok()) << d.error();
        MotionFrame t;
        ASSERT_TRUE(d.render(0, f, t));
        const PartEstimate& face = t[PartId::Face];
        const BodyLayout b;
        // radius = mean semi-axis; height = 2 * semi-axis y.
        const double heightPx = face.radius * 2.0 * b.faceAxes.y / (0.5 * (b.faceAxes.x + b.faceAxes.y));
        EXPECT_NEAR(heightPx / c.height, share, 0.002) << share;
        EXPECT_GT(face.y - heightPx / 2, 0.0) << share;  // the face stays in frame
        EXPECT_NEAR(face.x, t0[PartId::Face].x, 0.5) << share;  // centred as before
        const double hand = t[PartId::RightHand].radius;
        EXPECT_GT(hand, prevHand) << share;
        prevHand = hand;
        EXPECT_NEAR(hand / t0[PartId::RightHand].radius, face.radius / t0[PartId::Face].radius, 1e-3) << share;
        for (PartId id : kAllParts) {
            if (t[id].state != TrackState::Tracking) continue;
            EXPECT_TRUE(layer::isSkin(d.lastLayers().at<std::uint8_t>(cv::Point(cvRound(t[id].x), cvRound(t[id].y)))))
                << share << " " << toString(id);
        }
        EXPECT_EQ(t[PartId::RightHand].z, t0[PartId::RightHand].z);  // z stays relative to the first frame
    }
    SynthConfig bad = base;
    for (double share : {0.05, 0.5, -0.1}) {
        bad.faceHeightShare = share;
        EXPECT_FALSE(SyntheticDriver(bad).ok()) << share;
    }
}

TEST(SyntheticDriver, MirroredFlipsTheFramesAndTheTruth) {
    SynthConfig c = smallConfig("head_roll");
    c.background = Background::Cluttered;
    SynthConfig m = c;
    m.mirrored = true;
    const float wf = static_cast<float>(c.width);
    SyntheticDriver a(c), b(m);
    ASSERT_TRUE(b.ok()) << b.error();
    cv::Mat fa, fb, flipped;
    MotionFrame ta, tb;
    bool rolled = false;
    for (std::int64_t i : {0, 20, 45, 70}) {
        ASSERT_TRUE(a.render(i, fa, ta));
        ASSERT_TRUE(b.render(i, fb, tb));
        cv::flip(fa, flipped, 1);
        EXPECT_EQ(cv::norm(fb, flipped, cv::NORM_INF), 0.0) << i;
        cv::flip(a.lastLayers(), flipped, 1);
        EXPECT_EQ(cv::norm(b.lastLayers(), flipped, cv::NORM_INF), 0.0) << i;
        for (PartId id : kAllParts) {
            EXPECT_FLOAT_EQ(tb[id].x, wf - 1.0f - ta[id].x) << i;
            EXPECT_EQ(tb[id].y, ta[id].y);
            EXPECT_EQ(tb[id].part, ta[id].part);
            EXPECT_EQ(tb[id].state, ta[id].state);
            EXPECT_EQ(tb[id].shape, ta[id].shape);
        }
        EXPECT_EQ(tb[PartId::Face].rollDeg, -ta[PartId::Face].rollDeg);
        rolled = rolled || ta[PartId::Face].rollDeg != 0.0f;
        for (std::size_t s = 0; s < 2; ++s) {
            ASSERT_EQ(tb.chains[s].size(), ta.chains[s].size());
            for (std::size_t k = 0; k < ta.chains[s].size(); ++k)
                EXPECT_FLOAT_EQ(tb.chains[s][k].x, wf - 1.0f - ta.chains[s][k].x);
        }
    }
    EXPECT_TRUE(rolled);
    // The person's right hand is now on the image's right.
    ASSERT_TRUE(b.render(0, fb, tb));
    EXPECT_GT(tb[PartId::RightHand].x, wf / 2.0f);
}

TEST(SyntheticDriver, SkinBackgroundIsLargelySkinColouredAndStatic) {
    SynthConfig c = smallConfig("steering");
    c.background = Background::Skin;
    SyntheticDriver d(c);
    ASSERT_TRUE(d.ok()) << d.error();
    cv::Mat f0, f1, ycc, skin;
    MotionFrame t;
    ASSERT_TRUE(d.render(0, f0, t));
    // The background pixels (layer 0) that a YCrCb skin box accepts.
    cv::cvtColor(f0, ycc, cv::COLOR_BGR2YCrCb);
    cv::inRange(ycc, cv::Scalar(30, 133, 77), cv::Scalar(255, 180, 130), skin);
    const cv::Mat bg = d.lastLayers() == layer::kBackground;
    const double share = double(cv::countNonZero(skin & bg)) / cv::countNonZero(bg);
    EXPECT_GT(share, 0.25);
    // Static: the background is the same in a later frame wherever no part covers it in either.
    const cv::Mat bg0 = bg.clone();
    ASSERT_TRUE(d.render(40, f1, t));
    cv::Mat both = bg0 & (d.lastLayers() == layer::kBackground), diff;
    cv::erode(both, both, cv::Mat());
    cv::absdiff(f0, f1, diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    double maxDiff = 0;
    cv::minMaxLoc(diff, nullptr, &maxDiff, nullptr, nullptr, both);
    EXPECT_LE(maxDiff, 1.0);
    EXPECT_EQ(*parseBackground("skin"), Background::Skin);
}

TEST(SyntheticDriver, CrossingsAreMarkedOccluded) {
    // In each crossing case some part is mostly hidden at some time, and visible at the start.
    for (const char* scenario : {"cross_hands", "hands_over_face"}) {
        SyntheticDriver d(smallConfig(scenario));
        cv::Mat f;
        MotionFrame t;
        int occluded = 0;
        bool firstVisible = false;
        while (d.next(f, t)) {
            if (t.frameIndex == 0)
                firstVisible = t[PartId::RightHand].state == TrackState::Tracking &&
                               t[PartId::LeftHand].state == TrackState::Tracking && t[PartId::Face].state == TrackState::Tracking;
            for (PartId id : kAllParts) occluded += t[id].state == TrackState::Occluded;
        }
        EXPECT_TRUE(firstVisible) << scenario;
        EXPECT_GT(occluded, 5) << scenario;
    }
}

TEST(SyntheticDriver, CrossHandsOccludesTheHandBehindAtTheCrossing) {
    SyntheticDriver d(smallConfig("cross_hands"));
    cv::Mat f;
    MotionFrame t;
    bool leftHiddenWhileRightInFront = false, rightHiddenWhileLeftInFront = false;
    while (d.next(f, t)) {
        const float gap = std::hypot(t[PartId::RightHand].x - t[PartId::LeftHand].x, t[PartId::RightHand].y - t[PartId::LeftHand].y);
        if (gap < 5.0f) {
            if (d.lastPose().rightArmInFront) {
                EXPECT_EQ(t[PartId::RightHand].state, TrackState::Tracking);
                leftHiddenWhileRightInFront |= t[PartId::LeftHand].state == TrackState::Occluded;
            } else {
                EXPECT_EQ(t[PartId::LeftHand].state, TrackState::Tracking);
                rightHiddenWhileLeftInFront |= t[PartId::RightHand].state == TrackState::Occluded;
            }
        }
    }
    EXPECT_TRUE(leftHiddenWhileRightInFront);
    EXPECT_TRUE(rightHiddenWhileLeftInFront);
}

TEST(SyntheticDriver, HandsOnArmsLaysEachHandOnTheOtherForearm) {
    // 2-a: at some time each palm centre lies on the other arm's forearm, drawn on top of it.
    SyntheticDriver d(smallConfig("hands_on_arms"));
    cv::Mat f;
    MotionFrame t;
    std::array<bool, 2> piled{false, false};
    while (d.next(f, t)) {
        for (int side : {kRight, kLeft}) {
            const PartEstimate& p = t.parts[static_cast<std::size_t>(side)];
            const std::uint8_t other = side == kRight ? layer::kLeftArm : layer::kRightArm;
            const std::uint8_t own = side == kRight ? layer::kRightArm : layer::kLeftArm;
            // The hand covers the other forearm: just beside its palm (across the forearm) the
            // other forearm shows, and at the palm centre the hand itself does.
            const cv::Point c(cvRound(p.x), cvRound(p.y));
            if (d.lastLayers().at<std::uint8_t>(c) != own + layer::kHand) continue;
            const PartEstimate& q = t.parts[static_cast<std::size_t>(1 - side)];
            const bool handsApart = std::hypot(p.x - q.x, p.y - q.y) > 3.0f * p.radius;
            int forearmAround = 0;
            for (int dy = -30; dy <= 30; dy += 2)
                for (int dx = -30; dx <= 30; dx += 2) {
                    const cv::Point r = c + cv::Point(dx, dy);
                    if (r.x < 0 || r.y < 0 || r.x >= 320 || r.y >= 240) continue;
                    forearmAround += d.lastLayers().at<std::uint8_t>(r) == other + layer::kForearm;
                }
            if (handsApart && forearmAround > 20) piled[static_cast<std::size_t>(side)] = true;
        }
    }
    EXPECT_TRUE(piled[0]);
    EXPECT_TRUE(piled[1]);
}

TEST(SyntheticDriver, ArmReachStraightensTheArmsAndBringsTheHandsNearer) {
    // Arms stretched towards the camera: at reach 1 the elbow lies on the shoulder-wrist line (both
    // segments foreshortened alike), the hands are drawn larger and their palms stay where the
    // scenario puts them; reach 0 is the standard drawing, and only 0..1 is accepted.
    SynthConfig base = smallConfig("steering");
    base.sleeve = Sleeve::None;
    SyntheticDriver d0(base);
    cv::Mat f0, f;
    MotionFrame t0, t;
    ASSERT_TRUE(d0.render(10, f0, t0));
    SynthConfig stretched = base;
    stretched.armReach = 1.0;
    SyntheticDriver d(stretched);
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_TRUE(d.render(10, f, t));
    for (PartId id : {PartId::RightHand, PartId::LeftHand}) {
        EXPECT_NEAR(t[id].x, t0[id].x, 1e-3) << toString(id);
        EXPECT_NEAR(t[id].y, t0[id].y, 1e-3) << toString(id);
        EXPECT_NEAR(t[id].radius / t0[id].radius, 1.0 + BodyLayout::reachHandGrowth, 1e-3) << toString(id);
        EXPECT_EQ(t[id].z, t0[id].z) << toString(id);  // z stays relative to the first frame
        EXPECT_TRUE(layer::isSkin(d.lastLayers().at<std::uint8_t>(cv::Point(cvRound(t[id].x), cvRound(t[id].y)))));
    }
    EXPECT_GT(cv::norm(f, f0, cv::NORM_L1), 0.0);  // the arms are drawn differently
    BodyLayout body;
    body.armReach = 1.0;
    const Pose& pose = d.lastPose();
    for (int side : {kRight, kLeft}) {
        const ArmPose arm = poseArm(body, side, pose.palm[static_cast<std::size_t>(side)],
                                    pose.handScale[static_cast<std::size_t>(side)]);
        const cv::Point2d sw = arm.wrist - arm.shoulder, se = arm.elbow - arm.shoulder;
        EXPECT_NEAR(sw.cross(se), 0.0, 1e-9) << side;  // on the line
        EXPECT_NEAR(std::hypot(se.x, se.y) / std::hypot(sw.x, sw.y), body.upperArm / (body.upperArm + body.forearm), 1e-9);
        const ArmPose hanging = poseArm(BodyLayout{}, side, arm.palm, 1.0);
        EXPECT_GT(std::abs(sw.cross(hanging.elbow - hanging.shoulder)), 1e-4) << side;  // the standard arm bends
    }
    SynthConfig bad = base;
    for (double reach : {-0.1, 1.5, std::nan("")}) {
        bad.armReach = reach;
        SyntheticDriver b(bad);
        EXPECT_FALSE(b.ok()) << reach;
        EXPECT_NE(b.error().find("arm reach"), std::string::npos) << b.error();
    }
}

TEST(SyntheticDriver, CrossArmsCrossesTheForearmsButNotTheHands) {
    // 1-b: the forearm segments (wrist to elbow) intersect in an X, while the hands stay apart.
    SyntheticDriver d(smallConfig("cross_arms"));
    cv::Mat f;
    MotionFrame t;
    int crossedFrames = 0;
    float closest = 1e9f;
    auto side = [](cv::Point2f a, cv::Point2f b, cv::Point2f p) { return (b - a).cross(p - a); };
    while (d.next(f, t)) {
        const PartEstimate &r = t[PartId::RightHand], &l = t[PartId::LeftHand];
        closest = std::min(closest, std::hypot(r.x - l.x, r.y - l.y) - (r.radius + l.radius));
        const BodyLayout body;
        const Pose& pose = d.lastPose();
        const ArmPose ar = poseArm(body, kRight, pose.palm[0], pose.handScale[0]);
        const ArmPose al = poseArm(body, kLeft, pose.palm[1], pose.handScale[1]);
        const cv::Point2f a1(ar.wrist), a2(ar.elbow), b1(al.wrist), b2(al.elbow);
        const bool intersect = side(a1, a2, b1) * side(a1, a2, b2) < 0 && side(b1, b2, a1) * side(b1, b2, a2) < 0;
        crossedFrames += intersect;
    }
    EXPECT_GT(crossedFrames, 60);  // held crossed for a second in each of the two cycles
    EXPECT_GT(closest, 0.0f);
}

TEST(SyntheticDriver, DepthMakesPartsBiggerWhenNearer) {
    SyntheticDriver d(smallConfig("depth"));
    cv::Mat f;
    MotionFrame t;
    float maxZ = 0, minZ = 10, firstR = 0;
    bool radiusFollowsZ = true;
    while (d.next(f, t)) {
        const PartEstimate& r = t[PartId::RightHand];
        if (t.frameIndex == 0) {
            EXPECT_FLOAT_EQ(r.z, 1.0f);
            EXPECT_FLOAT_EQ(t[PartId::Face].z, 1.0f);
            firstR = r.radius;
        }
        radiusFollowsZ &= std::abs(r.radius - firstR * r.z) < 0.01f * firstR;
        maxZ = std::max(maxZ, r.z);
        minZ = std::min(minZ, r.z);
    }
    EXPECT_GT(maxZ, 1.3f);
    EXPECT_LT(minZ, 0.8f);
    EXPECT_TRUE(radiusFollowsZ);
}

TEST(SyntheticDriver, SteeringCirclesTheWheelThroughPlusMinus180) {
    SyntheticDriver d(smallConfig("steering"));
    cv::Mat f;
    MotionFrame t;
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    while (d.next(f, t)) {
        minX = std::min(minX, t[PartId::RightHand].x), maxX = std::max(maxX, t[PartId::RightHand].x);
        minY = std::min(minY, t[PartId::RightHand].y), maxY = std::max(maxY, t[PartId::RightHand].y);
    }
    // Wheel radius 0.16 of the height (38 px at 240): the hand spans the whole diameter both ways.
    EXPECT_NEAR(maxX - minX, 2 * 0.16 * 240, 2.0);
    EXPECT_NEAR(maxY - minY, 2 * 0.16 * 240, 2.0);
}

TEST(SyntheticDriver, ShapeTransitionsAreUnknownAndBothShapesOccur) {
    SyntheticDriver d(smallConfig("shapes"));
    cv::Mat f;
    MotionFrame t;
    int open = 0, fist = 0, unknown = 0;
    while (d.next(f, t))
        for (PartId id : {PartId::RightHand, PartId::LeftHand}) {
            open += t[id].shape == HandShape::Open;
            fist += t[id].shape == HandShape::Fist;
            unknown += t[id].shape == HandShape::Unknown;
        }
    EXPECT_GT(open, 100);
    EXPECT_GT(fist, 100);
    EXPECT_GT(unknown, 10);
    EXPECT_LT(unknown, open + fist);
}

TEST(SyntheticDriver, OpenHandAndFistDifferInContour) {
    // The open hand's outline is much longer for its area than the fist's (fingers).
    SyntheticDriver d(smallConfig("shapes"));
    cv::Mat f;
    MotionFrame t;
    double openRatio = 0, fistRatio = 0;
    while (d.next(f, t)) {
        const PartEstimate& r = t[PartId::RightHand];
        if (r.shape == HandShape::Unknown || r.state != TrackState::Tracking) continue;
        cv::Mat mask;
        cv::inRange(d.lastLayers(), cv::Scalar(layer::kRightArm + layer::kHand), cv::Scalar(layer::kRightArm + layer::kHandShade), mask);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
        double perimeter = 0, area = 0;
        for (const auto& c : contours) perimeter += cv::arcLength(c, true), area += cv::contourArea(c);
        const double ratio = perimeter * perimeter / std::max(area, 1.0);
        (r.shape == HandShape::Open ? openRatio : fistRatio) = std::max(r.shape == HandShape::Open ? openRatio : fistRatio, ratio);
        if (openRatio > 0 && fistRatio > 0) break;
    }
    ASSERT_GT(openRatio, 0);
    ASSERT_GT(fistRatio, 0);
    EXPECT_GT(openRatio, 1.5 * fistRatio);
}

TEST(SyntheticDriver, HeadRollIsReportedAndVisible) {
    SyntheticDriver d(smallConfig("head_roll"));
    cv::Mat f;
    MotionFrame t;
    float maxRoll = -90, minRoll = 90;
    while (d.next(f, t)) {
        maxRoll = std::max(maxRoll, t[PartId::Face].rollDeg), minRoll = std::min(minRoll, t[PartId::Face].rollDeg);
        if (std::abs(t[PartId::Face].rollDeg - 25.0f) < 0.01f) {
            // Rolled counter-clockwise in the image: the eye on the image's right is higher.
            cv::Mat iris;
            cv::inRange(d.lastLayers(), cv::Scalar(layer::kIris), cv::Scalar(layer::kIris), iris);
            const cv::Rect face(cvRound(t[PartId::Face].x) - 30, cvRound(t[PartId::Face].y) - 30, 60, 60);
            cv::Mat left = iris(face)(cv::Rect(0, 0, 30, 60)), right = iris(face)(cv::Rect(30, 0, 30, 60));
            const cv::Moments ml = cv::moments(left, true), mr = cv::moments(right, true);
            ASSERT_GT(ml.m00, 0);
            ASSERT_GT(mr.m00, 0);
            EXPECT_LT(mr.m01 / mr.m00, ml.m01 / ml.m00);
        }
    }
    EXPECT_GE(maxRoll, 25.0f);
    EXPECT_LE(minRoll, -35.0f);
}

TEST(SyntheticDriver, OptionsChangeTheImageButNotTheTruth) {
    SynthConfig plain = smallConfig("steering");
    plain.frames = 10;
    SynthConfig noisy = plain;
    noisy.noiseSigma = 6;
    noisy.motionBlur = true;
    noisy.jpegQuality = 60;
    noisy.lightingChanges = true;
    SyntheticDriver a(plain), b(noisy);
    cv::Mat fa, fb;
    MotionFrame ta, tb;
    while (a.next(fa, ta)) {
        ASSERT_TRUE(b.next(fb, tb));
        EXPECT_TRUE(sameTruth(ta, tb));
        EXPECT_GT(cv::norm(fa, fb, cv::NORM_L1) / double(fa.total()), 1.0);
    }
}

// Other faces, skin-coloured clothing and automatic exposure (issue 9 item 5) change what is
// seen, never the truth; frames stay independent of the order they are rendered in.
TEST(SyntheticDriver, BystandersSkinClothingAndExposureChangeTheImageOnly) {
    SynthConfig plain = smallConfig("drive", 5);
    plain.frames = 90;  // past the first exposure jump at 2.5 s
    SynthConfig hard = plain;
    hard.bystanders = 2;
    hard.clothing = "skin";
    hard.exposureChanges = true;
    ASSERT_TRUE(validate(hard).has_value());
    SyntheticDriver a(plain), b(hard);
    ASSERT_TRUE(b.ok()) << b.error();
    cv::Mat fa, fb;
    MotionFrame ta, tb;
    std::vector<cv::Mat> frames;
    double brightest = 0, darkest = 1e9;
    while (a.next(fa, ta)) {
        ASSERT_TRUE(b.next(fb, tb));
        EXPECT_TRUE(sameTruth(ta, tb)) << "frame " << ta.frameIndex;
        frames.push_back(fb.clone());
        const double mean = cv::mean(fb)[1];
        brightest = std::max(brightest, mean);
        darkest = std::min(darkest, mean);
    }
    EXPECT_GT(brightest - darkest, 15.0);  // the exposure jumped
    // The bystanders are skin-coloured figures beside the driver's head: the top corners hold
    // skin pixels in the hard clip and none in the plain one.
    const auto skinShare = [](const cv::Mat& bgr, cv::Rect r) {
        cv::Mat ycc, in;
        cv::cvtColor(bgr(r), ycc, cv::COLOR_BGR2YCrCb);
        cv::inRange(ycc, cv::Scalar(0, 135, 85), cv::Scalar(255, 180, 135), in);
        return cv::countNonZero(in) / static_cast<double>(r.area());
    };
    const cv::Rect left(0, 0, 100, 120), right(220, 0, 100, 120);
    EXPECT_GT(skinShare(frames[0], left) + skinShare(frames[0], right), 0.05);
    EXPECT_LT(skinShare(fa, left) + skinShare(fa, right), 0.01);
    SyntheticDriver c(hard);
    cv::Mat again;
    MotionFrame t;
    ASSERT_TRUE(c.render(80, again, t));
    EXPECT_EQ(cv::norm(again, frames[80], cv::NORM_INF), 0.0);
    hard.bystanders = 3;
    EXPECT_FALSE(validate(hard).has_value());
}

TEST(SyntheticDriver, PhotoBackgroundFallsBackWhenMissing) {
    SynthConfig c = smallConfig("steering");
    c.background = Background::Photo;
    c.photoDir = "/nonexistent/photos";
    SyntheticDriver d(c);
    ASSERT_TRUE(d.ok());
    EXPECT_NE(d.warning().find("/nonexistent/photos"), std::string::npos);
    cv::Mat f;
    MotionFrame t;
    EXPECT_TRUE(d.next(f, t));
}

TEST(SyntheticDriver, PhotoBackgroundUsesOpencvDocPhotos) {
    SynthConfig c = smallConfig("steering");
    c.background = Background::Photo;
    if (!std::filesystem::exists(c.photoDir)) GTEST_SKIP() << c.photoDir << " missing (install opencv-doc)";
    SyntheticDriver photo(c);
    c.background = Background::Cluttered;
    SyntheticDriver clutter(c);
    ASSERT_TRUE(photo.ok());
    EXPECT_TRUE(photo.warning().empty()) << photo.warning();
    cv::Mat a, b;
    MotionFrame t;
    ASSERT_TRUE(photo.next(a, t));
    ASSERT_TRUE(clutter.next(b, t));
    // The corners are background: a photograph there, not the generated clutter.
    EXPECT_GT(cv::norm(a(cv::Rect(0, 0, 40, 40)), b(cv::Rect(0, 0, 40, 40)), cv::NORM_L1), 1000.0);
}

TEST(SyntheticDriver, BadConfigsAreRejectedWithOneLine) {
    auto check = [](SynthConfig c, const std::string& mention) {
        SyntheticDriver d(c);
        EXPECT_FALSE(d.ok());
        EXPECT_NE(d.error().find(mention), std::string::npos) << d.error();
        EXPECT_EQ(d.error().find('\n'), std::string::npos);
        cv::Mat f;
        MotionFrame t;
        EXPECT_FALSE(d.next(f, t));
    };
    SynthConfig c;
    c.scenario = "juggling";
    check(c, "juggling");
    c = {};
    c.width = 100;
    check(c, "size");
    c = {};
    c.height = 2000;
    check(c, "size");
    c = {};
    c.fps = std::nan("");
    check(c, "fps");
    c = {};
    c.skin = "green";
    check(c, "skin");
    c = {};
    c.noiseSigma = -1;
    check(c, "noise");
}

// A hand's shape is in the truth only while the whole hand can be seen: not while the frame's
// edge cuts part of it off (the pedals' reverse zone lowers the left hand to the bottom edge; the
// hand is drawn a second time unclipped to count what is outside) and not while the other hand
// hides part of it (crossed hands). Each unknown shape says why.
TEST(SyntheticDriver, ShapeIsUnknownWhileTheHandIsNotWhollyInView) {
    for (const char* scenario : {"pedals", "cross_hands"}) {
        SyntheticDriver d(smallConfig(scenario));
        ASSERT_TRUE(d.ok()) << d.error();
        std::array<int, 5> reasons{};
        cv::Mat frame;
        MotionFrame t;
        while (d.next(frame, t)) {
            for (int s = 0; s < 2; ++s) {
                const PartEstimate& h = t.parts[static_cast<std::size_t>(s)];
                const ShapeTruth why = d.lastShapeTruth()[static_cast<std::size_t>(s)];
                ++reasons[static_cast<std::size_t>(why)];
                EXPECT_EQ(h.shape == HandShape::Unknown, why != ShapeTruth::Known) << scenario << " frame " << t.frameIndex;
                if (why == ShapeTruth::Hidden) {
                    EXPECT_LT(h.confidence, 1.0f - static_cast<float>(kShapeHiddenFraction)) << scenario;
                }
                if (why == ShapeTruth::Known) {
                    EXPECT_GE(h.confidence, 1.0f - static_cast<float>(kShapeHiddenFraction)) << scenario;
                }
                if (why == ShapeTruth::Clipped) {
                    // Some of the hand is beyond an edge: its centre is within finger reach of one.
                    const float reach = 3.0f * h.radius;
                    EXPECT_TRUE(h.x < reach || h.y < reach || h.x >= 320.0f - reach || h.y >= 240.0f - reach)
                        << scenario << " frame " << t.frameIndex;
                }
            }
        }
        const auto count = [&](ShapeTruth w) { return reasons[static_cast<std::size_t>(w)]; };
        EXPECT_GT(count(ShapeTruth::Known), 100) << scenario;  // most frames are still judged
        if (std::string(scenario) == "pedals") {
            EXPECT_GT(count(ShapeTruth::Clipped), 10);
        } else {
            EXPECT_GT(count(ShapeTruth::Hidden), 10);
        }
    }
}

}  // namespace
}  // namespace hd::synth
