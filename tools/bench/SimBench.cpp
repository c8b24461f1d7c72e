// sim_bench: how fast the simulation runs on one core. Prints a table: simulated time / wall time and
// the cost of one step, for one car on the default circuit driven by the autopilot (the goal is >= 500x
// real time), next to a baseline in the same run (the same car parked on flat ground, where a step is
// little more than Bullet's own work).
//
// Each scenario runs --repeats times (default 5) from a fresh world and the median run is reported: on a
// shared machine the fastest run flatters (it is the one that happened to miss every other process),
// while the median is what a run usually costs. The autopilot must finish every lap it was asked for;
// a run that does not is a failure (exit status 1), not a fast row.
//
// Usage: sim_bench [--data-dir DIR] [--laps N] [--repeats N]

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim/Autopilot.h"
#include "sim/Simulation.h"
#include "tools/synth/ToolCli.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
    std::string name;
    double simS = 0;
    double wallS = 0;
    unsigned long long ticks = 0;
    bool complete = true;  ///< the scenario did what it was asked (every lap finished)
};

void print(const Row& r, double baselineUs) {
    const double us = r.wallS * 1e6 / static_cast<double>(r.ticks);
    std::printf("| %-44s | %8.1f | %7.3f | %8llu | %9.0fx | %7.2f | %6.2f |\n", r.name.c_str(), r.simS, r.wallS, r.ticks,
                r.simS / r.wallS, us, us / baselineUs);
}

Row parked(double hz, double seconds) {
    hd::SimulationSettings s;
    s.tickRateHz = hz;
    hd::Simulation sim(nullptr, s);
    const auto ticks = static_cast<unsigned long long>(seconds * hz);
    const auto t0 = Clock::now();
    for (unsigned long long i = 0; i < ticks; ++i) sim.step(hd::Controls{});
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    return {"flat ground, parked (baseline), " + std::to_string(static_cast<int>(hz)) + " Hz", sim.time(), wall, ticks};
}

// The lap times are written to *lapTimes (the same in every run: the simulation is deterministic).
Row autopilotLaps(const std::shared_ptr<const hd::Track>& track, double hz, int laps, std::vector<double>* lapTimes) {
    hd::SimulationSettings s;
    s.tickRateHz = hz;
    hd::Simulation sim(track, s);
    hd::Autopilot ap(*track, s.car);
    const auto t0 = Clock::now();
    unsigned long long ticks = 0;
    while (static_cast<int>(sim.laps().lapTimes().size()) < laps && sim.time() < 400.0 * laps) {
        sim.step(ap.drive(sim.car(), sim.trackStatus().projection));
        ++ticks;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    *lapTimes = sim.laps().lapTimes();
    return {"default circuit, autopilot, " + std::to_string(laps) + " laps, " + std::to_string(static_cast<int>(hz)) + " Hz",
            sim.time(), wall, ticks, static_cast<int>(lapTimes->size()) >= laps};
}

// The run with the median wall time of `repeats` fresh runs (the upper one of the middle two for an
// even count). Every run must be complete; the first one that is not is returned instead.
template <class Run>
Row median(int repeats, Run run) {
    std::vector<Row> rows;
    for (int r = 0; r < repeats; ++r) {
        rows.push_back(run());
        if (!rows.back().complete) return rows.back();
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.wallS < b.wallS; });
    return rows[rows.size() / 2];
}

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    std::string dataDir = HANDDRIVE_DATA_DIR;
    int laps = 3;
    int repeats = 5;
    CLI::App app{"Simulation speed on one core: the autopilot on the default circuit beside a parked car on flat ground"};
    app.add_option("--data-dir", dataDir, "folder that holds assets/")->capture_default_str();
    app.add_option("--laps", laps, "autopilot laps per run")->check(CLI::Range(1, 100))->capture_default_str();
    app.add_option("--repeats", repeats, "fresh runs per scenario; the median is reported")
        ->check(CLI::Range(1, 101))
        ->capture_default_str();
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, "sim_bench")) return *rc;

    auto loaded = hd::Track::load(hd::trackPath(dataDir, "default"));
    if (!loaded) return hd::tools::failWith("sim_bench", loaded.error());
    auto track = std::make_shared<const hd::Track>(std::move(*loaded));

    const auto b0 = Clock::now();
    hd::Simulation build(track);
    const double buildMs = std::chrono::duration<double, std::milli>(Clock::now() - b0).count();

    std::vector<double> laps240, laps120;
    const Row base = median(repeats, [] { return parked(240.0, 120.0); });
    const double baseUs = base.wallS * 1e6 / static_cast<double>(base.ticks);
    const Row ap240 = median(repeats, [&] { return autopilotLaps(track, 240.0, laps, &laps240); });
    const Row ap120 = median(repeats, [&] { return autopilotLaps(track, 120.0, laps, &laps120); });
    for (const Row* r : {&ap240, &ap120}) {
        if (!r->complete) {
            std::fprintf(stderr, "sim_bench: %s: the autopilot finished %zu of %d laps in %.0f s simulated\n", r->name.c_str(),
                         (r == &ap240 ? laps240 : laps120).size(), laps, r->simS);
            return 1;
        }
    }

    std::printf("| %-44s | %8s | %7s | %8s | %10s | %7s | %6s |\n", "scenario (one core)", "sim s", "wall s", "ticks",
                "sim/wall", "us/step", "x base");
    std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(10, '-').c_str(),
                std::string(9, '-').c_str(), std::string(10, '-').c_str(), std::string(12, '-').c_str(),
                std::string(9, '-').c_str(), std::string(8, '-').c_str());
    print(base, baseUs);
    print(ap240, baseUs);
    print(ap120, baseUs);
    std::printf("\nmedian of %d runs each; x base = cost of one step relative to the parked baseline\n", repeats);
    std::printf("building the world for the default circuit (%zu samples): %.1f ms\n", track->samples().size(), buildMs);
    std::printf("autopilot lap times summed: %.3f s at 240 Hz, %.3f s at 120 Hz\n", sum(laps240), sum(laps120));
    return 0;
}
