#include "tools/synth/AccuracyScore.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "tracker/MotionCsv.h"

namespace hd::synth {
namespace {

// Hand-made CSVs: 300x400 frames (diagonal 500 px), 30 fps, hands 10 px in radius.
constexpr const char* kHeader = "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg\n";

struct Row {
    double rx = 80, ry = 200, lx = 220, ly = 200, fx = 150, fy = 80;
    std::string rState = "tracking", lState = "tracking", fState = "tracking";
    std::string rShape = "open", lShape = "open";
    double roll = 0;
};

std::string rows(int frame, const Row& r) {
    std::ostringstream s;
    const double t = frame / 30.0;
    s << frame << ',' << t << ",right_hand," << r.rx << ',' << r.ry << ",1,10," << r.rState << ',' << r.rShape << ",\n";
    s << frame << ',' << t << ",left_hand," << r.lx << ',' << r.ly << ",1,10," << r.lState << ',' << r.lShape << ",\n";
    s << frame << ',' << t << ",face," << r.fx << ',' << r.fy << ",1,30," << r.fState << ",," << r.roll << '\n';
    return s.str();
}

std::vector<MotionFrame> parse(const std::string& csv) {
    std::istringstream in(kHeader + csv);
    auto frames = readMotionCsv(in, "test.csv");
    EXPECT_TRUE(frames) << frames.error();
    return frames ? *frames : std::vector<MotionFrame>{};
}

AccuracyReport score(const std::string& truth, const std::string& tracked) {
    ScoreOptions o;
    o.width = 300;
    o.height = 400;
    auto r = scoreTracking(parse(truth), parse(tracked), o, "test");
    EXPECT_TRUE(r) << r.error();
    return r ? *r : AccuracyReport{};
}

TEST(AccuracyScore, KnownConstantErrors) {
    std::string truth, tracked;
    for (int i = 0; i < 20; ++i) {
        Row t, a;
        a.rx += 3, a.ry += 4;   // 5 px off
        a.lx -= 4, a.ly += 3;   // 5 px off
        a.fy += 6;              // 6 px off
        a.roll = 4;
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.frames, 20);
    EXPECT_EQ(r.handSamples, 40);
    EXPECT_NEAR(r.medianErrorPx, 5.0, 1e-4);
    EXPECT_NEAR(r.p95ErrorPx, 5.0, 1e-4);
    EXPECT_NEAR(r.medianErrorPct, 1.0, 1e-4);  // 5 px of a 500 px diagonal
    EXPECT_NEAR(r.faceMedianErrorPx, 6.0, 1e-4);
    EXPECT_NEAR(r.rollMedianErrorDeg, 4.0, 1e-4);
    EXPECT_EQ(r.identitySwaps, 0);
    EXPECT_EQ(r.handFramesLost, 0);
    EXPECT_NEAR(r.shapeAccuracy, 1.0, 1e-9);
}

TEST(AccuracyScore, PercentileSeparatesTheTail) {
    std::string truth, tracked;
    for (int i = 0; i < 20; ++i) {
        Row t, a;
        a.rx += i < 19 ? 1.0 : 50.0;  // one bad frame of 40 hand samples
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_NEAR(r.medianErrorPx, 0.0, 1e-4);  // half the samples (left hand) are exact
    EXPECT_NEAR(r.p95ErrorPx, 1.0, 1e-4);     // rank 38 of 40
    EXPECT_NEAR(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20}, 95), 19.0, 1e-9);
}

TEST(AccuracyScore, DeliberateSwapsAreCountedAsEvents) {
    std::string truth, tracked;
    for (int i = 0; i < 40; ++i) {
        Row t, a;
        const bool swapped = (i >= 5 && i < 10) || (i >= 20 && i < 30);
        if (swapped) std::swap(a.rx, a.lx), std::swap(a.ry, a.ly);
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.identitySwaps, 2);
    EXPECT_EQ(r.swapFrames, 15);
    // The table gives both: the events (column "swaps") and the frames spent swapped (the last).
    const std::string table = formatAccuracyTable({r});
    const std::string row = table.substr(table.find('\n') + 1);
    EXPECT_EQ(row.substr(row.find_last_not_of(" \n") - 1, 2), "15") << table;
    EXPECT_NE(table.find(" swapped\n"), std::string::npos) << table;
}

TEST(AccuracyScore, OneHandJumpingOntoTheOtherIsASwap) {
    std::string truth, tracked;
    for (int i = 0; i < 10; ++i) {
        Row t, a;
        if (i >= 4) a.rx = a.lx, a.ry = a.ly;  // both estimates on the left hand
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    EXPECT_EQ(score(truth, tracked).identitySwaps, 1);
}

TEST(AccuracyScore, OverlappingHandsAreNotASwap) {
    // While the true hands overlap, exchanged estimates are ambiguous; once apart, correct again.
    std::string truth, tracked;
    for (int i = 0; i < 10; ++i) {
        Row t, a;
        if (i >= 3 && i < 7) {
            t.rx = 150, t.lx = 155;
            a.rx = 155, a.lx = 150;
        }
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.identitySwaps, 0);
    EXPECT_EQ(r.swapFrames, 0);
}

TEST(AccuracyScore, SwapSortedOutWithinTheGraceAfterOverlapDoesNotCount) {
    // True hands overlap in frames 3..6. The tracker has them exchanged until frame 15 (0.3 s
    // after the hands separate at frame 7): within the 0.5 s grace, no swap. A second run keeps
    // them exchanged until frame 30 (0.8 s): one swap.
    for (auto [lastSwapped, swaps] : {std::pair{15, 0}, std::pair{30, 1}}) {
        std::string truth, tracked;
        for (int i = 0; i < 40; ++i) {
            Row t, a;
            if (i >= 3 && i < 7) t.rx = 150, t.lx = 155;
            if (i >= 3 && i <= lastSwapped) {
                a.rx = t.lx, a.lx = t.rx;
            } else {
                a.rx = t.rx, a.lx = t.lx;
            }
            truth += rows(i, t);
            tracked += rows(i, a);
        }
        EXPECT_EQ(score(truth, tracked).identitySwaps, swaps) << "swapped until frame " << lastSwapped;
    }
}

TEST(AccuracyScore, LostFramesAndMissingFramesCount) {
    std::string truth, tracked;
    for (int i = 0; i < 10; ++i) {
        Row t, a;
        if (i >= 3 && i < 6) a.rState = "lost", a.rx = 0, a.ry = 0;
        truth += rows(i, t);
        if (i != 8) tracked += rows(i, a);  // frame 8 missing entirely: both hands lost
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.handFramesLost, 3 + 2);
    EXPECT_EQ(r.handSamples, 20 - 5);
    EXPECT_NEAR(r.medianErrorPx, 0.0, 1e-4);  // lost frames do not pollute the error statistics
}

TEST(AccuracyScore, RecoveryTimeAfterOcclusion) {
    // Right hand occluded in frames 2..4, visible again at 5; the tracker is 20 px off at 5 and 6
    // (tolerance: max(10 px radius, 2% of 500 px) = 10 px) and back on it at 7: 2 frames = 1/15 s.
    std::string truth, tracked;
    for (int i = 0; i < 12; ++i) {
        Row t, a;
        if (i >= 2 && i <= 4) t.rState = "occluded";
        if (i >= 2 && i <= 6) a.rx += 20;
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.occlusions, 1);
    ASSERT_EQ(r.recoveryS.size(), 1u);
    EXPECT_NEAR(r.recoveryS[0], 2.0 / 30.0, 1e-5);
    EXPECT_EQ(r.handSamples, 24 - 3);  // occluded truth frames are not in the position error
}

TEST(AccuracyScore, NeverRecoveringIsInfinite) {
    std::string truth, tracked;
    for (int i = 0; i < 8; ++i) {
        Row t, a;
        if (i == 2) t.lState = "occluded";
        if (i >= 2) a.lx += 40;
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    ASSERT_EQ(r.recoveryS.size(), 1u);
    EXPECT_TRUE(std::isinf(r.recoveryS[0]));
    EXPECT_NE(formatAccuracyTable({r}).find("never"), std::string::npos);
}

TEST(AccuracyScore, ShapeAccuracyExcludesTransitions) {
    std::string truth, tracked;
    for (int i = 0; i < 20; ++i) {
        Row t, a;
        t.rShape = i < 10 ? "open" : i < 12 ? "unknown" : "fist";
        t.lShape = "fist";
        a.rShape = "open";  // wrong on the 8 fist frames; transitions not counted
        a.lShape = "fist";
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_EQ(r.shapeSamples, 18 + 20);
    EXPECT_NEAR(r.shapeAccuracy, 30.0 / 38.0, 1e-9);
    EXPECT_TRUE(r.trackerGivesShapes);
}

TEST(AccuracyScore, TrackerWithoutShapesIsMarked) {
    std::string truth, tracked;
    for (int i = 0; i < 5; ++i) {
        Row t, a;
        a.rShape = a.lShape = "unknown";
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    const AccuracyReport r = score(truth, tracked);
    EXPECT_FALSE(r.trackerGivesShapes);
    EXPECT_NEAR(r.shapeAccuracy, 0.0, 1e-9);
    EXPECT_NE(formatAccuracyTable({r}).find("n/a"), std::string::npos);
}

TEST(AccuracyScore, RollErrorWrapsAround) {
    std::string truth, tracked;
    for (int i = 0; i < 5; ++i) {
        Row t, a;
        t.roll = 179;
        a.roll = -179;
        truth += rows(i, t);
        tracked += rows(i, a);
    }
    EXPECT_NEAR(score(truth, tracked).rollMedianErrorDeg, 2.0, 1e-3);
}

TEST(AccuracyScore, UnusableInputIsAnError) {
    ScoreOptions o;
    EXPECT_FALSE(scoreTracking({}, parse(rows(0, {})), o, "x"));
    const auto bad = scoreTracking(parse(rows(0, {})), parse(rows(5, {})), o, "clip");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().find("clip"), std::string::npos);
    EXPECT_EQ(bad.error().find('\n'), std::string::npos);
}

}  // namespace
}  // namespace hd::synth
