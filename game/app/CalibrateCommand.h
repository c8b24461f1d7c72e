#pragma once
// `handdrive calibrate`: the guided gesture calibration (gesture/Calibration.h) from a video, the
// demo driver or a webcam, headless; stores the profile (gesture/GestureProfile.h) and prints
// what it learned.

#include <expected>
#include <filesystem>
#include <string>

namespace CLI {
class App;
}

namespace hd {

struct CalibrateOptions {
    std::string input = "demo";         ///< demo, camera, camera:N or a video file
    std::filesystem::path profile;      ///< where to store it; empty = defaultProfilePath()
    std::filesystem::path dataDir;      ///< holds assets/ (the demo's track)
    double startS = -1.0;               ///< where the sequence starts in the input, s; < 0 = the input's default (demo: after its get-ready second, else 0)
    bool mirrored = false;
    std::string size;                   ///< resize frames to WxH
};

/// Runs a calibration; returns the one-line description of the profile it stored, or the reason it failed.
std::expected<std::string, std::string> runCalibration(const CalibrateOptions& options);

/// Registers the `calibrate` subcommand.
void addCalibrateCommand(CLI::App& app);

}  // namespace hd
