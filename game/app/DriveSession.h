#pragma once
// DriveSession: one drive of the `handdrive drive` command: the track, the simulation, who drives
// (a script or the autopilot), the telemetry file, and when it ends. The headless loop lives in
// runHeadless(); a windowed or recording front end can own a DriveSession and call step() itself
// from its own loop (FixedTimestep), overriding the controls with live input where it has some.

#include <cstdio>
#include <expected>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "app/MotionRecorder.h"
#include "sim/Autopilot.h"
#include "sim/DriveScript.h"
#include "sim/Simulation.h"
#include "sim/Telemetry.h"

namespace hd {

/// Track name that selects the endless flat asphalt of the physics tests (no laps).
inline constexpr std::string_view kFlatGround = "flat";

struct DriveOptions {
    std::string track = "default";                   ///< name of assets/tracks/<name>.json, or "flat"
    std::optional<std::filesystem::path> car;        ///< car settings JSON (CarSettingsFile.h); default: CarSettings{}
    std::filesystem::path dataDir;                   ///< folder holding assets/ (default: the source tree)
    std::optional<std::filesystem::path> script;     ///< JSON timeline (DRIVE_SCRIPT.md)
    bool autopilot = false;                          ///< built-in driver instead of a script
    std::optional<double> durationS;                 ///< simulated seconds; default: script end + 5 s, autopilot 3 laps, else unlimited
    std::optional<int> laps;                         ///< stop after this many completed laps
    std::optional<std::filesystem::path> telemetry;  ///< CSV output
    double telemetryIntervalS = 0.0;                 ///< seconds between rows, 0 = every tick
    double tickRateHz = 240.0;                       ///< physics ticks per simulated second
};

class DriveSession {
public:
    /// Loads the track and the script and opens the telemetry file; the error is one line naming the
    /// file and what was expected.
    static std::expected<std::unique_ptr<DriveSession>, std::string> create(const DriveOptions& options);

    /// Controls the script or autopilot wants for the next tick (default Controls if neither drives).
    Controls plannedControls() const;
    /// Runs one tick with these controls and records telemetry.
    void step(const Controls& controls);
    /// True once the duration or lap count is reached.
    bool finished() const;
    /// Puts the car back on the track (Simulation::resetToTrack), noting it in the motion recording.
    void resetToTrack();
    /// Records every step's controls and every reset into `recorder` (null: none); it must outlive
    /// the session's steps. Motion frames are the gesture drive's to record.
    void setRecorder(MotionRecorder* recorder) { recorder_ = recorder; }
    MotionRecorder* recorder() const { return recorder_; }

    const Simulation& simulation() const { return *sim_; }
    Simulation& simulation() { return *sim_; }
    const DriveOptions& options() const { return options_; }
    /// Simulated seconds this drive lasts.
    double durationS() const { return durationS_; }

private:
    DriveSession() = default;

    DriveOptions options_;
    std::shared_ptr<const Track> track_;
    std::unique_ptr<Simulation> sim_;
    std::optional<DriveScript> script_;
    std::optional<Autopilot> autopilot_;
    std::ofstream telemetryFile_;
    std::optional<TelemetryWriter> telemetry_;
    double durationS_ = 0.0;
    MotionRecorder* recorder_ = nullptr;
};

/// Runs the session to its end as fast as possible, calling afterTick (if set) after every tick.
/// Returns the wall-clock time it took, s.
double runHeadless(DriveSession& session, const std::function<void(const Simulation&)>& afterTick = {});

/// One-paragraph summary of a finished drive (laps, lap times, speed-up over real time) for stdout.
std::string driveSummary(const DriveSession& session, double wallS);

}  // namespace hd
