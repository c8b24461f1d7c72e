// tracker_accuracy: runs HandDrive's tracker and the CamShift baseline on the same synthetic
// frames (generated in memory) and prints one accuracy table, side by side.
//
//   tracker_accuracy [--scenarios a,b,...] [--sizes 320x240,640x480] [--background plain]
//                    [--noise 2] [--seed 1] [--out-dir DIR]

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "synth/SyntheticDriver.h"
#include "tools/bench/HandDriveUnderTest.h"
#include "tools/synth/AccuracyScore.h"
#include "tools/synth/CamShiftBaseline.h"
#include "tools/synth/SizeArg.h"
#include "tools/synth/ToolCli.h"
#include "tracker/MotionCsv.h"

namespace {

/// One run of one tracker on one clip, with what the target summary needs.
struct Run {
    std::string scenario, size, tracker;
    hd::synth::AccuracyReport report;
};

bool isFig7(const std::string& scenario) {
    return scenario == "cross_hands" || scenario == "cross_arms" || scenario == "hands_on_arms" || scenario == "hands_over_face";
}

/// The targets, per tracker and frame size: measured value and whether it is met.
std::string targetSummary(const std::vector<Run>& runs, const std::vector<std::string>& sizes,
                          const std::vector<std::string>& trackers) {
    std::string out = "Targets (median hand error <= 2% of the diagonal in every scenario; no identity swap in the four\n"
                      "Fig. 7 cases; shape accuracy >= 95% outside transitions, all scenarios pooled; face-roll median\n"
                      "error <= 5 deg in every scenario):\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-10s %-8s %18s %18s %18s %18s\n", "tracker", "size", "worst median %", "Fig.7 swaps",
                  "shape % (pooled)", "worst roll deg");
    out += line;
    for (const auto& tracker : trackers)
        for (const auto& size : sizes) {
            double worstMedian = 0, worstRoll = 0, shapeRight = 0, shapeAll = 0;
            bool medianMissing = false;  // some scenario where the tracker never had a hand
            int swaps = 0, fig7Runs = 0, fig7Blind = 0;  // blind: the tracker never had a hand in that clip
            bool shapes = false, any = false;
            for (const auto& r : runs) {
                if (r.tracker != tracker || r.size != size) continue;
                any = true;
                const auto& a = r.report;
                if (std::isnan(a.medianErrorPct)) medianMissing = true;
                else worstMedian = std::max(worstMedian, a.medianErrorPct);
                if (!std::isnan(a.rollMedianErrorDeg)) worstRoll = std::max(worstRoll, a.rollMedianErrorDeg);
                if (isFig7(r.scenario)) {
                    swaps += a.identitySwaps;
                    ++fig7Runs;
                    fig7Blind += a.handSamples == 0;
                }
                if (a.trackerGivesShapes) shapes = true;
                if (a.shapeSamples > 0) shapeRight += a.shapeAccuracy * a.shapeSamples, shapeAll += a.shapeSamples;
            }
            if (!any) continue;
            auto mark = [](bool ok) { return ok ? " ok " : " MISS"; };
            char shape[32] = "n/a MISS";
            if (shapes && shapeAll > 0) std::snprintf(shape, sizeof shape, "%.1f%s", 100.0 * shapeRight / shapeAll, mark(shapeRight / shapeAll >= 0.95));
            char med[32], sw[32], roll[32];
            if (medianMissing) std::snprintf(med, sizeof med, "all lost%s", mark(false));
            else std::snprintf(med, sizeof med, "%.2f%s", worstMedian, mark(worstMedian <= 2.0));
            if (fig7Runs == 0) std::snprintf(sw, sizeof sw, "not run");
            else if (fig7Blind > 0) std::snprintf(sw, sizeof sw, "%d, %d blind%s", swaps, fig7Blind, mark(false));
            else std::snprintf(sw, sizeof sw, "%d%s", swaps, mark(swaps == 0));
            std::snprintf(roll, sizeof roll, "%.1f%s", worstRoll, mark(worstRoll <= 5.0));
            std::snprintf(line, sizeof line, "%-10s %-8s %18s %18s %18s %18s\n", tracker.c_str(), size.c_str(), med, sw, shape, roll);
            out += line;
        }
    return out;
}

constexpr std::string_view kTool = "tracker_accuracy";

int fail(const std::string& message) { return hd::tools::failWith(kTool, message); }

}  // namespace

int main(int argc, char** argv) {
    using namespace hd::synth;
    std::vector<std::string> scenarios = Scenario::names();
    std::vector<std::string> sizes = {"320x240", "640x480"};
    std::string background = "plain", outDir, skin = "medium", sleeve = "long";
    double noise = 2.0;
    std::uint64_t seed = 1;
    std::int64_t maxFrames = 0;
    bool onlyBaseline = false, varyPerson = false;
    CLI::App app{"HandDrive tracker vs CamShift on the synthetic driver set"};
    app.add_option("--scenarios", scenarios, "scenarios to run (default: all)")->delimiter(',');
    app.add_option("--sizes", sizes, "frame sizes WxH")->delimiter(',');
    app.add_option("--background", background, "plain, cluttered, photo or skin");
    app.add_option("--skin", skin, "skin tone");
    app.add_option("--noise", noise, "sensor noise, grey levels");
    app.add_option("--seed", seed, "random seed");
    app.add_option("--frames", maxFrames, "frames per clip (default: the scenario's length)");
    app.add_option("--out-dir", outDir, "also write truth and tracked CSVs here, for handdrive-score");
    app.add_flag("--baseline-only", onlyBaseline, "run only CamShift");
    app.add_flag("--vary-person", varyPerson, "a build and seat position drawn from the seed");
    app.add_option("--sleeve", sleeve, "long (default), elbow, short or none");
    double faceHeight = 0.0;
    bool mirrored = false;
    app.add_flag("--mirrored", mirrored, "a selfie camera: frames and truth flipped left-right");
    bool tellMirrored = false;
    app.add_flag("--tell-mirrored", tellMirrored, "with --mirrored: tell HandDrive's tracker, as `handdrive --mirrored` does");
    app.add_option("--face-height", faceHeight, "distance: face height as a share of the frame, 0.08..0.35 (0 = standard)");
    double reach = 0.0;
    app.add_option("--reach", reach, "arms stretched towards the camera, 0..1 (0 = standard)");
    std::string clothing = "auto";
    app.add_option("--clothing", clothing, "blue, grey, red, green, black, white, skin, or auto");
    bool lighting = false, exposure = false;
    app.add_flag("--lighting", lighting, "slow lighting changes");
    app.add_flag("--exposure", exposure, "automatic exposure: the gain jumps every 2.5 s and settles");
    int bystanders = 0;
    app.add_option("--bystanders", bystanders, "other faces behind the driver, 0..2 (static figures)");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, kTool)) return *rc;
    const auto bg = parseBackground(background);
    if (!bg) return fail(bg.error());
    const auto sl = parseSleeve(sleeve);
    if (!sl) return fail(sl.error());
    if (!outDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(outDir, ec);
        if (ec) return fail(outDir + ": cannot create the output folder");
    }

    std::vector<AccuracyReport> reports;
    std::vector<Run> runs;
    std::vector<std::string> trackerNames;
    std::vector<std::string> timings;
    // Per size: how many hand-frames the truth gives a shape for, and why it leaves the others out.
    std::vector<std::array<long, 5>> shapeTruthCounts(sizes.size(), std::array<long, 5>{});
    for (std::size_t sizeIndex = 0; sizeIndex < sizes.size(); ++sizeIndex) {
        const std::string& sizeText = sizes[sizeIndex];
        const auto size = parseSize(sizeText);
        if (!size) return fail(size.error());
        for (const auto& scenario : scenarios) {
            SynthConfig config;
            config.scenario = scenario;
            config.width = size->width;
            config.height = size->height;
            config.seed = seed;
            config.skin = skin;
            config.background = *bg;
            config.noiseSigma = noise;
            config.frames = maxFrames;
            config.varyPerson = varyPerson;
            config.sleeve = *sl;
            config.faceHeightShare = faceHeight;
            config.armReach = reach;
            config.mirrored = mirrored;
            config.clothing = clothing;
            config.lightingChanges = lighting;
            config.exposureChanges = exposure;
            config.bystanders = bystanders;
            SyntheticDriver driver(config);
            if (!driver.ok()) return fail(driver.error());

            std::vector<std::unique_ptr<TrackerUnderTest>> trackers;
            hd::TrackerSettings told;
            told.mirrored = mirrored && tellMirrored;
            if (!onlyBaseline) trackers.push_back(std::make_unique<HandDriveUnderTest>(told));
            trackers.push_back(std::make_unique<CamShiftBaseline>());
            std::vector<std::vector<hd::MotionFrame>> tracked(trackers.size());
            std::vector<double> seconds(trackers.size(), 0.0);
            std::vector<hd::MotionFrame> truth;
            cv::Mat frame;
            hd::MotionFrame gt;
            while (driver.next(frame, gt)) {
                if (gt.frameIndex == 0)
                    for (auto& t : trackers) t->start(frame, gt);
                truth.push_back(gt);
                for (const ShapeTruth why : driver.lastShapeTruth()) ++shapeTruthCounts[sizeIndex][static_cast<std::size_t>(why)];
                for (std::size_t k = 0; k < trackers.size(); ++k) {
                    const auto t0 = std::chrono::steady_clock::now();
                    tracked[k].push_back(trackers[k]->track(frame, gt.frameIndex, gt.timeS));
                    seconds[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                }
            }
            ScoreOptions options;
            options.width = config.width;
            options.height = config.height;
            const std::string base = scenario + " " + sizeText;
            if (!outDir.empty()) {
                std::ofstream f(outDir + "/" + scenario + "_" + sizeText + "_truth.csv");
                hd::writeMotionCsvHeader(f);
                for (const auto& m : truth) hd::writeMotionCsvRows(f, m);
            }
            for (std::size_t k = 0; k < trackers.size(); ++k) {
                const auto r = scoreTracking(truth, tracked[k], options, base + " " + trackers[k]->name());
                if (!r) return fail(r.error());
                reports.push_back(*r);
                runs.push_back({scenario, sizeText, trackers[k]->name(), *r});
                if (std::find(trackerNames.begin(), trackerNames.end(), trackers[k]->name()) == trackerNames.end())
                    trackerNames.push_back(trackers[k]->name());
                char line[160];
                std::snprintf(line, sizeof line, "%-34s %8.3f ms/frame", r->name.c_str(),
                              1000.0 * seconds[k] / static_cast<double>(truth.size()));
                timings.push_back(line);
                if (!outDir.empty()) {
                    std::ofstream f(outDir + "/" + scenario + "_" + sizeText + "_" + trackers[k]->name() + ".csv");
                    hd::writeMotionCsvHeader(f);
                    for (const auto& m : tracked[k]) hd::writeMotionCsvRows(f, m);
                }
            }
            std::cerr << "." << std::flush;
        }
    }
    std::cerr << '\n';
    std::cout << "Synthetic set: background " << background << ", noise " << noise << ", seed " << seed << ", skin " << skin << (varyPerson ? ", varied person" : "")
              << (*sl != Sleeve::Long ? std::string(", sleeve ") + toString(*sl) : std::string())
              << (faceHeight > 0.0 ? ", face height " + std::to_string(faceHeight).substr(0, 4) : std::string())
              << (reach > 0.0 ? ", arm reach " + std::to_string(reach).substr(0, 4) : std::string())
              << (mirrored ? ", mirrored" : "") << (clothing != "auto" ? ", clothing " + clothing : std::string())
              << (lighting ? ", lighting" : "") << (exposure ? ", exposure" : "")
              << (bystanders > 0 ? ", bystanders " + std::to_string(bystanders) : std::string())
              << "\n\n";
    std::cout << formatAccuracyTable(reports) << '\n';
    std::cout << targetSummary(runs, sizes, trackerNames) << '\n';
    std::cout << "Shape truth (hand-frames, all scenarios): known, and left out of the shape score because\n"
                 "the hand is out of view, opening or closing, hidden by more than 10 %, or cut by the frame's edge:\n";
    for (std::size_t k = 0; k < sizes.size(); ++k) {
        const auto& c = shapeTruthCounts[k];
        std::printf("shape truth %-8s known %6ld  not in view %5ld  opening/closing %5ld  hidden %5ld  cut by the edge %5ld\n",
                    sizes[k].c_str(), c[0], c[1], c[2], c[3], c[4]);
    }
    std::cout << '\n';
    std::cout << "Tracking time (this run, this machine; the accuracy run is not a latency benchmark):\n";
    for (const auto& t : timings) std::cout << t << '\n';
    return 0;
}
