#pragma once
// Helpers of the end-to-end tests that drive `handdrive` from a video of a performed drive
// (`handdrive-synth --perform`): DriveInputFileTest.cpp and ReplayTest.cpp. Header-only; the test
// target defines HANDDRIVE_EXE, HANDDRIVE_SYNTH_EXE and HANDDRIVE_SOURCE_DIR.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "common/CliRun.h"

namespace hd::test {

/// A fresh folder for one test (the process id keeps parallel runs apart).
inline std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("handdrive_input_file_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

inline std::string readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// `handdrive` with a config folder of its own (no player's gesture profile leaks in).
inline CliRun handdrive(const std::filesystem::path& dir, const std::string& args) {
    return runCli("XDG_CONFIG_HOME=" + (dir / "config").string() + " " HANDDRIVE_EXE, args);
}

inline CliRun driveInput(const std::filesystem::path& dir, const std::string& input, const std::string& extra = "") {
    return handdrive(dir, "drive --headless --track default --data-dir " HANDDRIVE_SOURCE_DIR " --input " + input + " " + extra);
}

/// Lines of `output` that mention `what`.
inline int linesNaming(const std::string& output, const std::string& what) {
    std::istringstream in(output);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(what) != std::string::npos ? 1 : 0;
    return n;
}

/// A drive (autopilot, or a script FILE) of `seconds`, performed by the generator as a 320x240
/// MJPG video; returns the video, with the drive's telemetry beside it as drive.csv.
inline std::filesystem::path performedVideo(const std::filesystem::path& dir, const std::string& how, double seconds) {
    const auto telemetry = dir / "drive.csv", video = dir / "performed.avi";
    const CliRun d = handdrive(dir, "drive --headless --track default --data-dir " HANDDRIVE_SOURCE_DIR " " + how + " --duration " +
                                        std::to_string(seconds) + " --telemetry " + telemetry.string());
    EXPECT_EQ(d.status, 0) << d.output;
    const CliRun s = runCli(HANDDRIVE_SYNTH_EXE, "--perform " + telemetry.string() + " --size 320x240 --out " + video.string());
    EXPECT_EQ(s.status, 0) << s.output;
    return video;
}

}  // namespace hd::test
