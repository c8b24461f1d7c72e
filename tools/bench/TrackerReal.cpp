// tracker_real: HandDrive's tracker (and the CamShift baseline) on the small real test set
// (tests/data/real/, issue 9 item 6). One row per item: face and each hand found, and the error
// against the labels made by eye, as % of the frame diagonal; then a summary against the goals
// (every item acquired automatically, hands within 3 % of the diagonal).
//
//   tracker_real [--set tests/data/real/items.csv] [--still-frames 60] [--score-frames 30]
//                [--trackers handdrive,camshift] [--out-dir DIR] [--require-goals]
//
// A still photograph is fed as a clip of `--still-frames` identical frames at 30 fps, so that
// acquisition can settle, and its last `--score-frames` frames are scored against the frame-0
// labels. A video is fed as it is and scored on its labelled frames. Per part and item: found =
// not `lost` in the last scored frame (what the tracker reports, right or wrong); error = median
// over the scored frames where it is not lost. `ids`: "ok" when both hands are within 3 % as
// labelled, "swapped" when they are with the two identities exchanged, else "-"; `exchanged`: the
// worse hand's median error with the identities exchanged.
// Exit status 0 when every item ran (goals met or not), 2 for a bad set or option, 1 with
// --require-goals when a goal is missed.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/bench/HandDriveUnderTest.h"
#include "tools/bench/RealSet.h"
#include "tools/synth/CamShiftBaseline.h"
#include "tools/synth/ToolCli.h"
#include "tracker/MotionCsv.h"

namespace {

constexpr std::string_view kTool = "tracker_real";
constexpr double kHandGoalPct = 3.0;  // issue 9: hands within 3 % of the diagonal

int fail(const std::string& message) { return hd::tools::failWith(kTool, message); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PartScore {
    bool labelled = false;  // in view in the labels
    bool found = false;     // not lost in the last scored frame
    double errorPct = kNaN; // median over the scored frames where found
};

struct ItemScore {
    std::string name;
    hd::bench::Mirroring mirroring = hd::bench::Mirroring::No;
    std::array<PartScore, 3> parts{};  // by PartId
    double swappedHandsPct = kNaN;     // worse hand's error with the two identities exchanged (median)
    int scoredFrames = 0;
};

double median(std::vector<double> v) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double distancePct(const hd::PartEstimate& a, const hd::PartEstimate& b, double diagonal) {
    return 100.0 * std::hypot(a.x - b.x, a.y - b.y) / diagonal;
}

ItemScore runItem(hd::synth::TrackerUnderTest& tracker, const hd::bench::RealItem& item, const hd::bench::RealClip& clip,
                  const std::string& csvOut) {
    ItemScore score;
    score.name = item.name;
    score.mirroring = item.mirroring;
    const cv::Mat& first = clip.frames.front();
    const double diagonal = std::hypot(first.cols, first.rows);
    // CamShift starts from the truth of its first frame: the labels (frame 0 of a video must be labelled for it).
    hd::MotionFrame startTruth;
    for (const auto& l : clip.labels)
        if (l) {
            startTruth = *l;
            break;
        }
    tracker.start(first, startTruth);
    std::array<std::vector<double>, 3> errors;
    std::vector<double> swapped;
    std::array<bool, 3> lastFound{};
    std::ofstream csv;
    if (!csvOut.empty()) {
        csv.open(csvOut);
        hd::writeMotionCsvHeader(csv);
    }
    for (std::size_t i = 0; i < clip.order.size(); ++i) {
        const hd::MotionFrame m = tracker.track(clip.frames[clip.order[i]], static_cast<std::int64_t>(i), clip.timesS[i]);
        if (csv.is_open()) hd::writeMotionCsvRows(csv, m);
        if (!clip.labels[i]) continue;
        const hd::MotionFrame& label = *clip.labels[i];
        ++score.scoredFrames;
        for (const hd::PartId part : hd::kAllParts) {
            const auto k = static_cast<std::size_t>(part);
            if (label[part].state == hd::TrackState::Lost) continue;
            score.parts[k].labelled = true;
            lastFound[k] = m[part].state != hd::TrackState::Lost;
            if (lastFound[k]) errors[k].push_back(distancePct(m[part], label[part], diagonal));
        }
        const auto& r = m[hd::PartId::RightHand];
        const auto& l = m[hd::PartId::LeftHand];
        if (r.state != hd::TrackState::Lost && l.state != hd::TrackState::Lost &&
            label[hd::PartId::RightHand].state != hd::TrackState::Lost && label[hd::PartId::LeftHand].state != hd::TrackState::Lost)
            swapped.push_back(std::max(distancePct(r, label[hd::PartId::LeftHand], diagonal),
                                       distancePct(l, label[hd::PartId::RightHand], diagonal)));
    }
    for (std::size_t k = 0; k < 3; ++k) {
        score.parts[k].found = score.parts[k].labelled && lastFound[k];
        score.parts[k].errorPct = median(errors[k]);
    }
    score.swappedHandsPct = median(swapped);
    return score;
}

std::string cell(const PartScore& p) {
    if (!p.labelled) return "   -        ";
    char buf[32];
    if (std::isnan(p.errorPct)) std::snprintf(buf, sizeof buf, "%s   lost   ", p.found ? "y" : "n");
    else std::snprintf(buf, sizeof buf, "%s %7.2f %% ", p.found ? "y" : "n", p.errorPct);
    return buf;
}

bool handWithinGoal(const PartScore& p) { return !p.labelled || (p.found && p.errorPct <= kHandGoalPct); }

/// Prints one tracker's table and summary; returns whether the goals are met.
bool printTable(const std::string& trackerName, const std::vector<ItemScore>& scores, bool automatic) {
    std::printf("\n%s%s\n", trackerName.c_str(), automatic ? "" : " (started from the labels: not an automatic acquisition)");
    std::printf("%-22s %-8s %-13s %-13s %-13s %-9s %s\n", "item", "mirrored", "face", "right hand", "left hand", "ids", "exchanged");
    int acquired = 0, handsIn = 0, handsLabelled = 0;
    std::vector<double> handErrors, faceErrors;
    for (const ItemScore& s : scores) {
        const PartScore& f = s.parts[static_cast<std::size_t>(hd::PartId::Face)];
        const PartScore& r = s.parts[static_cast<std::size_t>(hd::PartId::RightHand)];
        const PartScore& l = s.parts[static_cast<std::size_t>(hd::PartId::LeftHand)];
        const bool all = (!f.labelled || f.found) && (!r.labelled || r.found) && (!l.labelled || l.found);
        acquired += all ? 1 : 0;
        for (const PartScore* h : {&r, &l})
            if (h->labelled) {
                ++handsLabelled;
                handsIn += handWithinGoal(*h) ? 1 : 0;
                handErrors.push_back(h->found && !std::isnan(h->errorPct) ? h->errorPct : std::numeric_limits<double>::infinity());
            }
        if (f.found && !std::isnan(f.errorPct)) faceErrors.push_back(f.errorPct);
        // Identities, judged only where one assignment puts both hands within the goal: "ok" as
        // labelled, "swapped" with the two exchanged (for an item whose mirroring is unknown, the
        // labels may be the exchanged ones), "-" when neither does.
        const double labelledWorse = std::max(r.errorPct, l.errorPct);
        const char* ids = labelledWorse <= kHandGoalPct        ? "ok"
                          : s.swappedHandsPct <= kHandGoalPct ? "swapped"
                                                              : "-";
        char swappedText[32] = "-";
        if (!std::isnan(s.swappedHandsPct)) std::snprintf(swappedText, sizeof swappedText, "%.2f %%", s.swappedHandsPct);
        std::printf("%-22s %-8s %-13s %-13s %-13s %-9s %s\n", s.name.c_str(), std::string(hd::bench::toString(s.mirroring)).c_str(),
                    cell(f).c_str(), cell(r).c_str(), cell(l).c_str(), ids, swappedText);
    }
    const double handMedian = median(handErrors);
    const double faceMedian = median(faceErrors);
    const bool goals = acquired == static_cast<int>(scores.size()) && handsIn == handsLabelled;
    char handText[32] = "lost";  // a lost hand counts as an infinite error in the median
    if (std::isfinite(handMedian)) std::snprintf(handText, sizeof handText, "%.2f %%", handMedian);
    std::printf("summary %s: acquired (face and both hands found) %d/%zu items; hands within %.0f %% of the diagonal %d/%d; "
                "median hand error %s; median face error %.2f %% (%zu faces found); goals %s\n",
                trackerName.c_str(), acquired, scores.size(), kHandGoalPct, handsIn, handsLabelled, handText, faceMedian,
                faceErrors.size(), goals ? "met" : "NOT met");
    return goals;
}

}  // namespace

int main(int argc, char** argv) {
    std::string setPath = std::string(HANDDRIVE_SOURCE_DIR) + "/tests/data/real/items.csv";
    int stillFrames = 60;
    int scoreFrames = 30;
    std::string trackers = "handdrive,camshift";
    std::string outDir;
    bool requireGoals = false;
    CLI::App app{"HandDrive's tracker on the real test set (tests/data/real), against labels made by eye"};
    app.add_option("--set", setPath, "manifest of the set (item,media,labels,mirrored)");
    app.add_option("--still-frames", stillFrames, "a still photograph is tracked as this many identical frames at 30 fps");
    app.add_option("--score-frames", scoreFrames, "the last this many frames of a still are scored");
    app.add_option("--trackers", trackers, "comma-separated: handdrive, camshift");
    app.add_option("--out-dir", outDir, "also write each item's tracked MotionCsv there (TRACKER_ITEM.csv)");
    app.add_flag("--require-goals", requireGoals, "exit 1 when HandDrive misses a goal");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, kTool)) return *rc;
    if (stillFrames < 1 || scoreFrames < 1 || scoreFrames > stillFrames)
        return fail("--still-frames and --score-frames: expected 1 <= score-frames <= still-frames");
    const bool runHandDrive = trackers.find("handdrive") != std::string::npos;
    const bool runCamShift = trackers.find("camshift") != std::string::npos;
    if (!runHandDrive && !runCamShift) return fail("--trackers: expected handdrive and/or camshift");

    const auto items = hd::bench::readRealSet(setPath);
    if (!items) return fail(items.error());
    if (!outDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(outDir, ec);
        if (ec) return fail(outDir + ": cannot create the folder (" + ec.message() + ")");
    }
    std::vector<hd::bench::RealClip> clips;
    for (const auto& item : *items) {
        auto clip = hd::bench::loadRealClip(item, stillFrames, scoreFrames);
        if (!clip) return fail(clip.error());
        clips.push_back(std::move(*clip));
    }
    std::printf("real set %s: %zu items; stills tracked as %d frames at 30 fps, the last %d scored; errors %% of the diagonal\n",
                setPath.c_str(), items->size(), stillFrames, scoreFrames);

    bool handDriveGoals = true;
    auto runAll = [&](const std::string& name, auto makeTracker, bool automatic) {
        std::vector<ItemScore> scores;
        for (std::size_t i = 0; i < items->size(); ++i) {
            const auto& item = (*items)[i];
            hd::TrackerSettings settings;
            settings.mirrored = item.mirroring == hd::bench::Mirroring::Yes;
            std::unique_ptr<hd::synth::TrackerUnderTest> tracker = makeTracker(settings);
            const std::string csv = outDir.empty() ? "" : outDir + "/" + name + "_" + item.name + ".csv";
            scores.push_back(runItem(*tracker, item, clips[i], csv));
        }
        return printTable(name, scores, automatic);
    };
    if (runHandDrive)
        handDriveGoals = runAll("HandDrive", [](const hd::TrackerSettings& s) { return std::make_unique<hd::synth::HandDriveUnderTest>(s); }, true);
    if (runCamShift)
        runAll("CamShift", [](const hd::TrackerSettings&) { return std::make_unique<hd::synth::CamShiftBaseline>(); }, false);
    std::printf("goals (issue 9): every item acquired automatically, hands within %.0f %% of the diagonal\n", kHandGoalPct);
    return requireGoals && runHandDrive && !handDriveGoals ? 1 : 0;
}
