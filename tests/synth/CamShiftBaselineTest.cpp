#include "tools/synth/CamShiftBaseline.h"

#include <gtest/gtest.h>

#include "synth/SyntheticDriver.h"
#include "tools/synth/AccuracyScore.h"

namespace hd::synth {
namespace {

TEST(CamShiftBaseline, FollowsAnIsolatedHand) {
    // Pedals: the hands never meet; plain CamShift keeps both within a few percent.
    SynthConfig c;
    c.scenario = "pedals";
    c.width = 320;
    c.height = 240;
    SyntheticDriver d(c);
    CamShiftBaseline cs;
    std::vector<MotionFrame> truth, tracked;
    cv::Mat f;
    MotionFrame t;
    while (d.next(f, t)) {
        if (t.frameIndex == 0) cs.start(f, t);
        truth.push_back(t);
        tracked.push_back(cs.track(f, t.frameIndex, t.timeS));
    }
    ScoreOptions o;
    o.width = 320;
    o.height = 240;
    const auto r = scoreTracking(truth, tracked, o, "pedals");
    ASSERT_TRUE(r) << r.error();
    EXPECT_LT(r->medianErrorPct, 3.0);
    EXPECT_EQ(r->identitySwaps, 0);
    EXPECT_FALSE(r->trackerGivesShapes);
}

TEST(CamShiftBaseline, BadFramesGiveLostNotACrash) {
    SynthConfig c;
    c.width = 320;
    c.height = 240;
    SyntheticDriver d(c);
    cv::Mat f;
    MotionFrame t;
    ASSERT_TRUE(d.next(f, t));
    CamShiftBaseline cs;
    cs.start(f, t);
    for (const cv::Mat& bad : {cv::Mat(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), cv::Mat(240, 320, CV_8UC4, cv::Scalar(0))}) {
        const MotionFrame m = cs.track(bad, 1, 0.03);
        for (PartId id : kAllParts) EXPECT_EQ(m[id].state, TrackState::Lost);
    }
    // A frame with nobody in it: no crash; whatever it reports is finite.
    const MotionFrame m = cs.track(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 160, 40)), 2, 0.07);
    for (PartId id : kAllParts) EXPECT_TRUE(std::isfinite(m[id].x) && std::isfinite(m[id].y));
}

}  // namespace
}  // namespace hd::synth
