// sim_bench: how fast the simulation runs on one core. Prints a table: simulated time / wall time and
// the cost of one step, for one car on the default circuit driven by the autopilot (the goal is >= 500x
// real time), next to a baseline in the same run (the same car parked on flat ground, where a step is
// little more than Bullet's own work).
//
// Each scenario runs --repeats times (default 5) from a fresh world and the fastest run is reported:
// on a shared machine the fastest run is the one least disturbed by other processes.
//
// Usage: sim_bench [--data-dir DIR] [--laps N] [--repeats N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "sim/Autopilot.h"
#include "sim/Simulation.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
    std::string name;
    double simS = 0;
    double wallS = 0;
    unsigned long long ticks = 0;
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

Row autopilotLaps(const std::shared_ptr<const hd::Track>& track, double hz, int laps, double* lapSum) {
    hd::SimulationSettings s;
    s.tickRateHz = hz;
    hd::Simulation sim(track, s);
    hd::Autopilot ap(*track, s.car);
    const auto t0 = Clock::now();
    unsigned long long ticks = 0;
    while (static_cast<int>(sim.laps().lapTimes().size()) < laps && sim.time() < 1200.0) {
        sim.step(ap.drive(sim.car(), sim.trackStatus().projection));
        ++ticks;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    *lapSum = 0;
    for (double t : sim.laps().lapTimes()) *lapSum += t;
    return {"default circuit, autopilot, " + std::to_string(laps) + " laps, " + std::to_string(static_cast<int>(hz)) + " Hz",
            sim.time(), wall, ticks};
}

}  // namespace

int main(int argc, char** argv) {
    std::string dataDir = HANDDRIVE_DATA_DIR;
    int laps = 3;
    int repeats = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--data-dir")) dataDir = argv[i + 1];
        else if (!std::strcmp(argv[i], "--laps")) laps = std::max(1, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--repeats")) repeats = std::max(1, std::atoi(argv[i + 1]));
    }
    auto loaded = hd::Track::load(hd::trackPath(dataDir, "default"));
    if (!loaded) {
        std::fprintf(stderr, "%s\n", loaded.error().c_str());
        return 1;
    }
    auto track = std::make_shared<const hd::Track>(std::move(*loaded));

    const auto b0 = Clock::now();
    hd::Simulation build(track);
    const double buildMs = std::chrono::duration<double, std::milli>(Clock::now() - b0).count();

    auto fastest = [&](auto run) {
        Row best = run();
        for (int r = 1; r < repeats; ++r) {
            Row again = run();
            if (again.wallS < best.wallS) best = again;
        }
        return best;
    };
    double lapSum240 = 0, lapSum120 = 0;
    const Row base = fastest([] { return parked(240.0, 120.0); });
    const double baseUs = base.wallS * 1e6 / static_cast<double>(base.ticks);
    const Row ap240 = fastest([&] { return autopilotLaps(track, 240.0, laps, &lapSum240); });
    const Row ap120 = fastest([&] { return autopilotLaps(track, 120.0, laps, &lapSum120); });

    std::printf("| %-44s | %8s | %7s | %8s | %10s | %7s | %6s |\n", "scenario (one core)", "sim s", "wall s", "ticks",
                "sim/wall", "us/step", "x base");
    std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(10, '-').c_str(),
                std::string(9, '-').c_str(), std::string(10, '-').c_str(), std::string(12, '-').c_str(),
                std::string(9, '-').c_str(), std::string(8, '-').c_str());
    print(base, baseUs);
    print(ap240, baseUs);
    print(ap120, baseUs);
    std::printf("\nfastest of %d runs each; x base = cost of one step relative to the parked baseline\n", repeats);
    std::printf("building the world for the default circuit (%zu samples): %.1f ms\n", track->samples().size(), buildMs);
    std::printf("autopilot lap times summed: %.3f s at 240 Hz, %.3f s at 120 Hz\n", lapSum240, lapSum120);
    return 0;
}
