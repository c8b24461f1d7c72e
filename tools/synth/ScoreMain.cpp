// handdrive-score: scores tracker CSVs against synthetic ground truth and prints one table.
//
//   handdrive-score --truth steering.csv --csv tracked.csv [--name steering] [--size 640x480]
//   (repeat --truth/--csv/--name to score several runs into one table)

#include <iostream>

#include <CLI/CLI.hpp>

#include "tools/synth/AccuracyScore.h"
#include "tools/synth/SizeArg.h"
#include "tools/synth/ToolCli.h"
#include "tracker/MotionCsv.h"

namespace {

constexpr std::string_view kTool = "handdrive-score";

int fail(const std::string& message) { return hd::tools::failWith(kTool, message); }

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> truths, csvs, names;
    std::string size = "640x480";
    double tolerance = 0.02;
    CLI::App app{"Scores tracker output against synthetic ground truth (HandDrive)"};
    app.add_option("--truth", truths, "ground-truth CSV from handdrive-synth (repeatable)")->required();
    app.add_option("--csv", csvs, "tracker CSV to score, one per --truth (repeatable)")->required();
    app.add_option("--name", names, "row label, one per --truth (default: the tracker CSV's path)");
    app.add_option("--size", size, "frame size WxH the videos were made at (the truth CSV does not record it)");
    app.add_option("--tolerance", tolerance, "recovery tolerance as a fraction of the diagonal (also at least the part's radius)");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, kTool)) return *rc;
    if (truths.size() != csvs.size())
        return fail("expected as many --csv as --truth files (" + std::to_string(truths.size()) + " --truth, " +
                    std::to_string(csvs.size()) + " --csv)");
    if (!names.empty() && names.size() != truths.size()) return fail("expected one --name per --truth, or none");
    const auto sz = hd::synth::parseSize(size);
    if (!sz) return fail(sz.error());
    if (!(tolerance > 0.0 && tolerance < 1.0)) return fail("--tolerance: expected a fraction between 0 and 1");

    hd::synth::ScoreOptions options;
    options.width = sz->width;
    options.height = sz->height;
    options.toleranceDiagFraction = tolerance;
    std::vector<hd::synth::AccuracyReport> reports;
    for (std::size_t i = 0; i < truths.size(); ++i) {
        const auto truth = hd::readMotionCsv(truths[i]);
        if (!truth) return fail(truth.error());
        const auto tracked = hd::readMotionCsv(csvs[i]);
        if (!tracked) return fail(tracked.error());
        const auto report = hd::synth::scoreTracking(*truth, *tracked, options, names.empty() ? csvs[i] : names[i]);
        if (!report) return fail(report.error());
        reports.push_back(*report);
    }
    std::cout << hd::synth::formatAccuracyTable(reports);
    return 0;
}
