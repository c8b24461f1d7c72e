#include "app/DriveCommand.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/DriveSession.h"

#ifndef HANDDRIVE_DATA_DIR
#define HANDDRIVE_DATA_DIR "."
#endif

namespace hd {

namespace {

int runDrive(const DriveOptions& options, bool headless) {
    if (!headless) {
        std::fputs("drive: only --headless is available in this build (expected --headless)\n", stderr);
        return 2;
    }
    if (options.script.has_value() == options.autopilot) {
        std::fputs("drive: expected exactly one of --script FILE or --autopilot\n", stderr);
        return 2;
    }
    auto session = DriveSession::create(options);
    if (!session) {
        std::fprintf(stderr, "%s\n", session.error().c_str());
        return 1;
    }
    const double wall = runHeadless(**session);
    std::fputs(driveSummary(**session, wall).c_str(), stdout);
    return 0;
}

}  // namespace

void addDriveCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("drive", "Drive the car: from a JSON script or with the autopilot");
    auto options = std::make_shared<DriveOptions>();
    auto headless = std::make_shared<bool>(false);
    options->dataDir = HANDDRIVE_DATA_DIR;
    auto scriptStr = std::make_shared<std::string>();
    auto telemetryStr = std::make_shared<std::string>();
    auto dataDirStr = std::make_shared<std::string>(options->dataDir.string());
    auto duration = std::make_shared<double>(0.0);
    auto laps = std::make_shared<int>(0);

    cmd->add_flag("--headless", *headless, "Run without a window, as fast as possible");
    auto* scriptOpt = cmd->add_option("--script", *scriptStr, "JSON drive script (see game/sim/DRIVE_SCRIPT.md)");
    auto* autoOpt = cmd->add_flag("--autopilot", options->autopilot, "Let the built-in autopilot drive");
    scriptOpt->excludes(autoOpt);
    cmd->add_option("--track", options->track, "Track name: assets/tracks/<NAME>.json, or 'flat' for endless flat asphalt")->capture_default_str();
    auto carStr = std::make_shared<std::string>();
    cmd->add_option("--car", *carStr, "Car settings JSON (e.g. assets/cars/compact.json); default: built-in compact");
    auto* durationOpt = cmd->add_option("--duration", *duration, "Simulated seconds (default: script end + 5 s; autopilot: 3 laps)");
    auto* lapsOpt = cmd->add_option("--laps", *laps, "Stop after this many completed laps")->check(CLI::PositiveNumber);
    cmd->add_option("--telemetry", *telemetryStr, "Write telemetry CSV here");
    cmd->add_option("--telemetry-interval", options->telemetryIntervalS, "Seconds between telemetry rows (0 = every tick)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--hz", options->tickRateHz, "Physics ticks per second")->check(CLI::Range(60.0, 1000.0))->capture_default_str();
    cmd->add_option("--data-dir", *dataDirStr, "Folder that holds assets/")->capture_default_str();

    cmd->callback([=] {
        DriveOptions o = *options;
        if (!scriptStr->empty()) o.script = *scriptStr;
        if (!telemetryStr->empty()) o.telemetry = *telemetryStr;
        if (!carStr->empty()) o.car = *carStr;
        o.dataDir = *dataDirStr;
        if (durationOpt->count() > 0) o.durationS = *duration;
        if (lapsOpt->count() > 0) o.laps = *laps;
        const int rc = runDrive(o, *headless);
        if (rc != 0) {
            std::fflush(stdout);
            std::exit(rc);  // the error line is already printed; CLI11 would add a --help hint
        }
    });
}

}  // namespace hd
