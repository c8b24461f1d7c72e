// Behaviour of the whole tracker on hand-drawn frames (tests/tracker/DrawnScene.*): finds the
// face and the hands by itself, follows them, keeps identities, reads shape, roll and z.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "DrawnScene.h"
#include "tracker/Tracker.h"

namespace hd {
namespace {

using test::DrawnScene;

float err(const PartEstimate& e, cv::Point2f truth) { return std::hypot(e.x - truth.x, e.y - truth.y); }

// Runs `frames` frames of a scene that `at(i)` describes; calls `check` on every result.
void run(Tracker& t, int frames, const std::function<DrawnScene(int)>& at,
         const std::function<void(int, const DrawnScene&, const MotionFrame&)>& check) {
    for (int i = 0; i < frames; ++i) {
        const DrawnScene s = at(i);
        const MotionFrame f = t.track(test::drawScene(s), i, i / 30.0);
        check(i, s, f);
    }
}

TEST(TrackerDrawn, FindsFaceAndHandsWithoutHelp) {
    Tracker t;
    MotionFrame last;
    run(t, 10, [](int) { return DrawnScene{}; }, [&](int, const DrawnScene&, const MotionFrame& f) { last = f; });
    const DrawnScene s;
    ASSERT_EQ(last[PartId::Face].state, TrackState::Tracking);
    ASSERT_EQ(last[PartId::RightHand].state, TrackState::Tracking);
    ASSERT_EQ(last[PartId::LeftHand].state, TrackState::Tracking);
    EXPECT_LT(err(last[PartId::Face], s.face), 0.3f * s.faceRadius);  // the drawn neck pulls it down a little
    // Unmirrored: the person's right hand is the one on the image's left.
    EXPECT_LT(err(last[PartId::RightHand], s.right.palm), 3.0f);
    EXPECT_LT(err(last[PartId::LeftHand], s.left.palm), 3.0f);
    EXPECT_EQ(last.chains[0].size(), 5u);
    EXPECT_NEAR(last[PartId::RightHand].z, 1.0f, 0.1f);
}

TEST(TrackerDrawn, MirroredCameraSwapsSides) {
    TrackerSettings st;
    st.mirrored = true;
    Tracker t(st);
    MotionFrame last;
    run(t, 6, [](int) { return DrawnScene{}; }, [&](int, const DrawnScene&, const MotionFrame& f) { last = f; });
    const DrawnScene s;
    EXPECT_LT(err(last[PartId::RightHand], s.left.palm), 3.0f);
    EXPECT_LT(err(last[PartId::LeftHand], s.right.palm), 3.0f);
}

TEST(TrackerDrawn, FollowsSteeringCircle) {
    Tracker t;
    float worst = 0;
    run(t, 90,
        [](int i) {
            DrawnScene s;
            const float a = 0.9f * std::sin(0.08f * static_cast<float>(i));  // +-52 degrees of wheel
            const cv::Point2f c(160, 170);
            s.right.palm = c + cv::Point2f(-50 * std::cos(a), 50 * std::sin(a));
            s.left.palm = c + cv::Point2f(50 * std::cos(a), -50 * std::sin(a));
            return s;
        },
        [&](int i, const DrawnScene& s, const MotionFrame& f) {
            if (i < 5) return;
            worst = std::max({worst, err(f[PartId::RightHand], s.right.palm), err(f[PartId::LeftHand], s.left.palm)});
        });
    EXPECT_LT(worst, 5.0f);
}

TEST(TrackerDrawn, FaceRollSign) {
    for (float roll : {-20.0f, 15.0f}) {
        Tracker t;
        MotionFrame last;
        run(t, 8,
            [&](int) {
                DrawnScene s;
                s.rollDeg = roll;
                return s;
            },
            [&](int, const DrawnScene&, const MotionFrame& f) { last = f; });
        EXPECT_NEAR(last[PartId::Face].rollDeg, roll, 5.0f) << roll;
    }
}

TEST(TrackerDrawn, OpenAndFistWithPressEvent) {
    Tracker t;
    int presses = 0, releases = 0;
    HandShape atOpen = HandShape::Unknown, atFist = HandShape::Unknown;
    for (int i = 0; i < 40; ++i) {
        DrawnScene s;
        s.right.shape = i < 20 ? HandShape::Open : HandShape::Fist;
        const MotionFrame f = t.track(test::drawScene(s), i, i / 30.0);
        if (i == 19) atOpen = f[PartId::RightHand].shape;
        if (i == 39) atFist = f[PartId::RightHand].shape;
        for (const ShapeEvent& e : t.shapeEvents()) {
            if (e.hand != PartId::RightHand) continue;
            (e.kind == ShapeEvent::Kind::Press ? presses : releases)++;
        }
    }
    EXPECT_EQ(atOpen, HandShape::Open);
    EXPECT_EQ(atFist, HandShape::Fist);
    EXPECT_EQ(presses, 1);
    EXPECT_EQ(releases, 0);
}

TEST(TrackerDrawn, NearerHandHasLargerZ) {
    Tracker t;
    MotionFrame last;
    run(t, 40,
        [](int i) {
            DrawnScene s;
            if (i >= 15) s.palmRadius = 9.0f * (1.0f + 0.3f * std::min(1.0f, static_cast<float>(i - 15) / 10.0f));
            return s;
        },
        [&](int, const DrawnScene&, const MotionFrame& f) { last = f; });
    EXPECT_GT(last[PartId::RightHand].z, 1.15f);
    EXPECT_LT(last[PartId::RightHand].z, 1.5f);
}

TEST(TrackerDrawn, EmptySceneIsLostThenFound) {
    Tracker t;
    MotionFrame f;
    DrawnScene nobody;
    nobody.faceVisible = false;
    nobody.right.visible = nobody.left.visible = false;
    for (int i = 0; i < 5; ++i) {
        f = t.track(test::drawScene(nobody), i, i / 30.0);
        for (PartId p : kAllParts) EXPECT_EQ(f[p].state, TrackState::Lost);
    }
    // The person sits down: found again without any user action.
    for (int i = 5; i < 40; ++i) f = t.track(test::drawScene(DrawnScene{}), i, i / 30.0);
    EXPECT_EQ(f[PartId::Face].state, TrackState::Tracking);
    EXPECT_EQ(f[PartId::RightHand].state, TrackState::Tracking);
    EXPECT_EQ(f[PartId::LeftHand].state, TrackState::Tracking);
}

TEST(TrackerDrawn, HandHiddenThenReacquired) {
    Tracker t;
    MotionFrame f;
    bool sawNotTracking = false;
    for (int i = 0; i < 120; ++i) {
        DrawnScene s;
        s.left.visible = !(i >= 10 && i < 70);
        f = t.track(test::drawScene(s), i, i / 30.0);
        if (i >= 12 && i < 70 && f[PartId::LeftHand].state != TrackState::Tracking) sawNotTracking = true;
        if (i >= 75) {
            EXPECT_EQ(f[PartId::LeftHand].state, TrackState::Tracking) << i;
            EXPECT_LT(err(f[PartId::LeftHand], s.left.palm), 4.0f) << i;
            EXPECT_LT(err(f[PartId::RightHand], s.right.palm), 4.0f) << i;
        }
    }
    EXPECT_TRUE(sawNotTracking);
}

TEST(TrackerDrawn, CrossedHandsKeepIdentities) {
    // Fig. 7 (1-a): the hands move towards each other, cross, and end on the other sides.
    Tracker t;
    const int n = 60;
    MotionFrame f;
    for (int i = 0; i < n; ++i) {
        DrawnScene s;
        const float k = std::clamp((static_cast<float>(i) - 10.0f) / 40.0f, 0.0f, 1.0f);
        s.right.palm = {110 + 100 * k, 170};
        s.left.palm = {210 - 100 * k, 165};
        f = t.track(test::drawScene(s), i, i / 30.0);
        if (i == n - 1) {
            EXPECT_LT(err(f[PartId::RightHand], s.right.palm), 6.0f);
            EXPECT_LT(err(f[PartId::LeftHand], s.left.palm), 6.0f);
        }
    }
}

TEST(TrackerDrawn, SameAccuracyAtTwiceTheResolution) {
    for (float k : {0.5f, 2.0f}) {
        Tracker t;
        MotionFrame last;
        run(t, 8, [&](int) { return test::scaled(DrawnScene{}, k); },
            [&](int, const DrawnScene&, const MotionFrame& f) { last = f; });
        const DrawnScene s = test::scaled(DrawnScene{}, k);
        ASSERT_EQ(last[PartId::RightHand].state, TrackState::Tracking) << k;
        EXPECT_LT(err(last[PartId::RightHand], s.right.palm), 3.0f * k) << k;
        EXPECT_LT(err(last[PartId::LeftHand], s.left.palm), 3.0f * k) << k;
        EXPECT_LT(err(last[PartId::Face], s.face), 0.35f * s.faceRadius) << k;
    }
}

}  // namespace
}  // namespace hd
