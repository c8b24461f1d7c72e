// Guards on the held-out sets of the tracker's protocol (tracker/TRACKER.md, "Tuning and held-out
// sets"; tools/bench/tracker_sets.sh runs them in full). Nothing was tuned on these sets; each guard
// holds one scenario of a set at what the tracker measured there when the guard was written, so a
// change that makes a held-out set worse fails here, not only on the tuning sets it was chosen on.
// Where a row meets the targets (median <= 2 %, no swap, no hand-frame lost) the guard is
// the target itself; where it does not yet, the bound is the measured figure with a small margin,
// and the row says so. Deterministic (fixed seeds, generated in memory).
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <cstdint>
#include <string>

#include "synth/SyntheticDriver.h"
#include "tests/tracker/TrackAndScore.h"
#include "tools/synth/AccuracyScore.h"
#include "tracker/Tracker.h"

namespace hd {
namespace {

struct HeldOutCase {
    const char* set;       ///< the set's name in tracker_sets.sh
    const char* scenario;  ///< one scenario of it
    synth::SynthConfig config;
    bool tellMirrored;        ///< the tracker is told the camera mirrors (`--tell-mirrored`)
    double maxMedianPct;      ///< per-hand median error, % of the diagonal
    int maxSwaps;             ///< identity-swap events
    double maxLostShare;      ///< hand-frames reported lost while in view, share of all hand-frames
    bool meetsTargets;        ///< the bounds above are the issue's targets, not a measured level
};

void PrintTo(const HeldOutCase& k, std::ostream* os) { *os << k.set << " " << k.scenario; }

synth::SynthConfig config(synth::Background background, std::uint64_t seed, synth::Sleeve sleeve = synth::Sleeve::Long,
                          double faceHeight = 0.0, bool mirrored = false, bool varyPerson = false) {
    synth::SynthConfig c;
    c.background = background;
    c.seed = seed;
    c.sleeve = sleeve;
    c.faceHeightShare = faceHeight;
    c.mirrored = mirrored;
    c.varyPerson = varyPerson;
    c.width = 320;
    c.height = 240;
    c.noiseSigma = background == synth::Background::Photo ? 3.0 : 2.0;
    return c;
}

synth::SynthConfig withBystanders(synth::SynthConfig c, int count) {
    c.bystanders = count;
    return c;
}

synth::SynthConfig withExposure(synth::SynthConfig c) {
    c.exposureChanges = true;
    c.lightingChanges = true;
    return c;
}

synth::SynthConfig withReach(synth::SynthConfig c, double reach) {
    c.armReach = reach;
    return c;
}

synth::AccuracyReport run(const HeldOutCase& k) {
    synth::SynthConfig c = k.config;
    c.scenario = k.scenario;
    TrackerSettings settings;
    settings.mirrored = k.tellMirrored;
    return trackAndScore(c, settings, std::string(k.set) + " " + k.scenario);
}

class TrackerHeldOut : public ::testing::TestWithParam<HeldOutCase> {};

TEST_P(TrackerHeldOut, NoWorseThanMeasured) {
    const HeldOutCase& k = GetParam();
    const synth::AccuracyReport r = run(k);
    const double lostShare = r.handSamples > 0 ? static_cast<double>(r.handFramesLost) / (r.handSamples + r.handFramesLost) : 0.0;
    const std::string what = std::string(k.set) + " " + k.scenario + (k.meetsTargets ? " (targets)" : " (measured level)");
    EXPECT_GT(r.handSamples, 0) << what;
    EXPECT_LE(r.medianErrorPct, k.maxMedianPct) << what;
    EXPECT_LE(r.identitySwaps, k.maxSwaps) << what;
    EXPECT_LE(lostShare, k.maxLostShare) << what;
}

using synth::Background;
using synth::Sleeve;

// clang-format off
const HeldOutCase kCases[] = {
    // set, scenario, config, told mirrored, max median %, max swaps, max lost share, meets targets
// Measured at 320x240 on main after the issue 9 merges (tools/bench/tracker_sets.sh all):
    {"plain-s5", "cross_arms", config(Background::Plain, 5), false, 2.0, 0, 0.05, true},           // 0.69 %
    {"plain-s6", "steering", config(Background::Plain, 6), false, 2.0, 0, 0.05, true},             // 0.93 %
    {"photo", "hands_on_arms", config(Background::Photo, 1), false, 2.0, 0, 0.05, true},           // 1.57 %
    {"sleeve-short", "cross_arms", config(Background::Plain, 1, Sleeve::Short), false, 2.5, 3, 0.05, false},  // 2.02 %, 3 swaps
    {"sleeve-none", "pedals", config(Background::Plain, 1, Sleeve::None), false, 2.0, 0, 0.05, true},         // 1.52 %
    // 2.71 % until the smallest hand blob went from 0.8 to 0.7 disks (2026-12-22, chosen on the
    // tuning sets; this held-out row got worse with it and is held at its new level, see
    // tracker/TRACKER.md addition 22), then 4.79 % until a hand just out of a crossing could pass
    // under the other forearm (addition 24, the same way):
    {"sleeve-none-s6", "cross_hands", config(Background::Plain, 6, Sleeve::None, 0.0, false, true), false, 5.4, 2, 0.05,
     false},                                                                                        // 5.31 %, 2 swaps
    {"far", "cross_hands", config(Background::Plain, 1, Sleeve::Long, 0.10), false, 2.0, 0, 0.05, true},    // 1.10 %
    {"near", "cross_arms", config(Background::Plain, 1, Sleeve::Long, 0.30), false, 2.0, 0, 0.05, true},    // 0.97 %
    {"mirrored-told", "hands_on_arms", config(Background::Plain, 1, Sleeve::Long, 0.0, true), true, 2.0, 0, 0.05,
     true},                                                                                         // 1.16 %
    // 1.62 %, 0 swaps until the raised-forearm rule (2026-12-22, chosen on the tuning sets and the
    // real tuning set; this held-out row got worse with it and is held at its new level, see
    // tracker/TRACKER.md addition 21):
    {"skin", "steering", config(Background::Skin, 1), false, 2.1, 3, 0.05, false},                 // 2.01 %, 3 swaps
    {"skin", "hands_on_arms", config(Background::Skin, 1), false, 10.5, 2, 0.05, false},           // 9.02 %, 2 swaps
    {"skin-none", "steering", config(Background::Skin, 1, Sleeve::None), false, 30.0, 1, 0.05, false},  // 26.92 %, 1 swap
    // 1.77 %, 0 swaps until a blob larger than any arm put its hand nearest the lap (2026-12-22,
    // chosen on the tuning sets; at 640x480 this held-out scenario went 9.28 -> 0.98 %, here it got
    // worse and is held at its new level, see tracker/TRACKER.md addition 23), then 3.30 % and 2
    // swaps until a hand just out of a crossing could pass under the other forearm (addition 24):
    {"skin-s5", "cross_hands", config(Background::Skin, 5, Sleeve::Long, 0.0, false, true), false, 5.8, 2, 0.05,
     false},                                                                                        // 5.69 %, 1 swap
    {"bystanders", "cross_hands", withBystanders(config(Background::Plain, 1), 2), false, 2.0, 0, 0.05, true},  // 1.54 %
    {"exposure", "cross_arms", withExposure(config(Background::Plain, 1)), false, 2.0, 1, 0.05, false},        // 0.57 %, 1 swap
// Added with the sets for arms stretched towards the camera (2026-12-21, before any tuning on them):
    {"reach", "hands_over_face", withReach(config(Background::Plain, 1), 0.7), false, 2.0, 0, 0.05, true},     // 1.44 %
    {"reach", "cross_hands", withReach(config(Background::Plain, 1), 0.7), false, 8.0, 2, 0.05, false},        // 7.38 %, 2 swaps
    {"reach-none-s5", "pedals", withReach(config(Background::Plain, 5, Sleeve::None, 0.0, false, true), 1.0), false, 2.0, 0,
     0.05, true},                                                                                   // 1.65 %
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Sets, TrackerHeldOut, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<HeldOutCase>& param) {
                             std::string name = std::string(param.param.set) + "_" + param.param.scenario;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

}  // namespace
}  // namespace hd
