#pragma once
// trackAndScore: one synthetic clip generated in memory, HandDrive's tracker run over it and
// scored against the clip's exact truth. Shared by the tuning-set guards (TrackerSyntheticTest)
// and the held-out guards (TrackerHeldOutTest).

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "synth/SyntheticDriver.h"
#include "tools/synth/AccuracyScore.h"
#include "tracker/Tracker.h"

namespace hd {

/// `seen(frameIndex)`: whether the tracker gets that frame (a 15 fps camera, dropped frames);
/// frames it does not get are not scored. Indices and timestamps are kept.
inline synth::AccuracyReport trackAndScore(const synth::SynthConfig& config, const TrackerSettings& settings,
                                           const std::string& name,
                                           const std::function<bool(std::int64_t)>& seen = {}) {
    synth::SyntheticDriver driver(config);
    EXPECT_TRUE(driver.ok()) << driver.error();
    Tracker tracker(settings);
    std::vector<MotionFrame> truth, tracked;
    cv::Mat frame;
    MotionFrame t;
    while (driver.next(frame, t)) {
        if (seen && !seen(t.frameIndex)) continue;
        truth.push_back(t);
        tracked.push_back(tracker.track(frame, t.frameIndex, t.timeS));
    }
    synth::ScoreOptions opt;
    opt.width = config.width;
    opt.height = config.height;
    auto report = synth::scoreTracking(truth, tracked, opt, name);
    EXPECT_TRUE(report.has_value()) << report.error();
    return report ? *report : synth::AccuracyReport{};
}

}  // namespace hd
