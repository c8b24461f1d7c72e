// `handdrive drive --input FILE` end to end, as a user runs it: a video of a person performing a
// drive (`handdrive-synth --perform`), driven headless twice (byte-identical telemetry), and the
// inputs that go wrong: a video cut short, garbage after a valid header, a missing file, a camera
// that is not there (drive and play) and a malformed camera spec. Each ends with one line naming
// the input.
//
// Exit codes of `drive --input FILE`: 0 when the drive ran and ended because the video ended, or
// was cut short after frames were read (the line says after how many); 2 when nothing could be
// opened or decoded (missing file, not a video, no such camera, a malformed spec).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/PerformedDrive.h"
#include "common/CliRun.h"
#include "tools/synth/TelemetryCsv.h"

namespace hd {
namespace {

using test::CliRun;
using test::countLines;

using test::driveInput;
using test::handdrive;
using test::linesNaming;
using test::performedVideo;
using test::readAll;
using test::tempDir;

struct SteerMatch {
    double rms = 0.0;
    double correlation = 0.0;
    int samples = 0;
};

/// The gesture drive's applied steer against the performed drive's, over the gesture drive's
/// [fromS, toS]: the video shows the drive 1 s late (the performer's rest), so gesture time t
/// shows drive time t - 1; `lagS` more allows for the pipeline's delay and the hands' lag.
SteerMatch compareSteer(const std::vector<synth::TelemetrySample>& performed,
                        const std::vector<synth::TelemetrySample>& gesture, double fromS, double toS,
                        double lagS = 0.0) {
    SteerMatch m;
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, sq = 0;
    for (const auto& g : gesture) {
        if (g.timeS < fromS || g.timeS > toS) continue;
        const double a = g.controls.steer, b = synth::sampleAt(performed, g.timeS - 1.0 - lagS).controls.steer;
        sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, sq += (a - b) * (a - b);
        ++m.samples;
    }
    if (m.samples == 0) return m;
    const double n = m.samples;
    m.rms = std::sqrt(sq / n);
    const double va = saa / n - (sa / n) * (sa / n), vb = sbb / n - (sb / n) * (sb / n);
    m.correlation = va > 0 && vb > 0 ? (sab / n - sa / n * sb / n) / std::sqrt(va * vb) : 0.0;
    return m;
}

TEST(DriveInputFile, PerformedAutopilotDriveIsDeterministicAndDrives) {
    const auto dir = tempDir("autopilot");
    const auto video = performedVideo(dir, "--autopilot", 12.0);
    const auto a = dir / "a.csv", b = dir / "b.csv";
    const CliRun ra = driveInput(dir, video.string(), "--telemetry " + a.string());
    const CliRun rb = driveInput(dir, video.string(), "--telemetry " + b.string());
    ASSERT_EQ(ra.status, 0) << ra.output;
    ASSERT_EQ(rb.status, 0) << rb.output;
    EXPECT_EQ(linesNaming(ra.output, "the video ended after 391 frames"), 1) << ra.output;
    const std::string ta = readAll(a), tb = readAll(b);
    ASSERT_GT(ta.size(), 1000u);
    EXPECT_TRUE(ta == tb) << "two drives from the same video gave different telemetry";

    const auto performed = synth::readTelemetryCsv((dir / "drive.csv").string());
    const auto gesture = synth::readTelemetryCsv(a.string());
    ASSERT_TRUE(performed.has_value()) << performed.error();
    ASSERT_TRUE(gesture.has_value()) << gesture.error();
    float top = 0.0f;
    for (const auto& s : *gesture) top = std::max(top, s.speedMps);
    EXPECT_GT(top * 3.6f, 10.0f);
    // Open loop (the car is not the autopilot's), so only the first seconds compare.
    const SteerMatch m = compareSteer(*performed, *gesture, 1.5, 6.0);
    std::printf("drive --input performed autopilot: top %.1f km/h; steer RMS %.4f over %d ticks (1.5..6 s)\n",
                static_cast<double>(top) * 3.6, m.rms, m.samples);
    EXPECT_LT(m.rms, 0.1);
    std::filesystem::remove_all(dir);
}

TEST(DriveInputFile, GestureSteerFollowsAPerformedWeave) {
    // The autopilot's first seconds on the default circuit are a straight; a scripted weave gives
    // the steer something to follow.
    const auto dir = tempDir("weave");
    const auto script = dir / "weave.json";
    std::ofstream(script) << R"([{"t": 0, "zone": "forward"}, {"t": 1.5, "steer": 0.3}, {"t": 2.5, "steer": -0.3},
                                 {"t": 3.5, "steer": 0.0}])";
    const auto video = performedVideo(dir, "--script " + script.string(), 6.0);
    const auto a = dir / "a.csv";
    const CliRun r = driveInput(dir, video.string(), "--telemetry " + a.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto performed = synth::readTelemetryCsv((dir / "drive.csv").string());
    const auto gesture = synth::readTelemetryCsv(a.string());
    ASSERT_TRUE(performed.has_value()) << performed.error();
    ASSERT_TRUE(gesture.has_value()) << gesture.error();
    const SteerMatch m = compareSteer(*performed, *gesture, 1.5, 6.0);
    // The gestures follow late: the 40 ms pipeline delay, the hands' 80 ms lag, the wheel filter.
    double bestLag = 0.0;
    SteerMatch best = m;
    for (int i = 1; i <= 25; ++i) {
        const SteerMatch l = compareSteer(*performed, *gesture, 1.5, 6.0, 0.02 * i);
        if (l.correlation > best.correlation) best = l, bestLag = 0.02 * i;
    }
    std::printf(
        "drive --input performed weave: steer RMS %.4f, correlation %.3f over %d ticks (1.5..6 s); "
        "best at %.2f s later: RMS %.4f, correlation %.3f\n",
        m.rms, m.correlation, m.samples, bestLag, best.rms, best.correlation);
    EXPECT_LT(m.rms, 0.2);
    EXPECT_GT(m.correlation, 0.6);
    EXPECT_GT(best.correlation, 0.9);
    EXPECT_LT(bestLag, 0.35);
    std::filesystem::remove_all(dir);
}

TEST(DriveInputFile, CorruptVideosEndTheDriveWithOneLine) {
    const auto dir = tempDir("corrupt");
    const auto video = performedVideo(dir, "--autopilot", 4.0);
    const std::string bytes = readAll(video);
    ASSERT_GT(bytes.size(), 20000u);
    // Cut in the middle: the frames before the cut drive, then the drive ends.
    const auto cut = dir / "cut.avi";
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    // A valid header and the first tenth of the frames, then garbage.
    const auto garbage = dir / "garbage.avi";
    {
        std::ofstream g(garbage, std::ios::binary);
        g << bytes.substr(0, bytes.size() / 10);
        std::uint32_t x = 12345;
        for (int i = 0; i < 100000; ++i) g.put(static_cast<char>((x = x * 1664525u + 1013904223u) >> 24));
    }
    for (const auto& f : {cut, garbage}) {
        const CliRun r = driveInput(dir, f.string());
        EXPECT_EQ(WEXITSTATUS(r.status), 0) << f << ": " << r.output;
        // One line says why the drive ended (no decoder chatter beside it), one counts the frames,
        // two summarise the drive.
        EXPECT_EQ(linesNaming(r.output, f.string() + ": the video ended after"), 1) << r.output;
        EXPECT_EQ(linesNaming(r.output, "frames from " + f.string() + " tracked"), 1) << r.output;
        EXPECT_EQ(countLines(r.output), 4) << r.output;
    }
    // Not a video at all: nothing to drive with.
    const auto noise = dir / "noise.avi";
    std::ofstream(noise, std::ios::binary) << bytes.substr(bytes.size() / 2, 5000);
    const CliRun n = driveInput(dir, noise.string());
    EXPECT_EQ(WEXITSTATUS(n.status), 2) << n.output;
    EXPECT_EQ(countLines(n.output), 1) << n.output;
    EXPECT_EQ(linesNaming(n.output, noise.string()), 1) << n.output;
    std::filesystem::remove_all(dir);
}

TEST(DriveInputFile, MissingFileIsOneLineAndFails) {
    const auto dir = tempDir("missing");
    const std::string missing = (dir / "no_such.avi").string();
    const CliRun r = driveInput(dir, missing);
    EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_EQ(linesNaming(r.output, missing + "': no such video file"), 1) << r.output;
    std::filesystem::remove_all(dir);
}

TEST(DriveInputFile, CamerasAreOneLineAndFail) {
    const auto dir = tempDir("camera");
    // No camera 7 on a test machine: `drive` (headless, live) and `play` both say so in one line
    // naming it, before any window opens (DISPLAY unset, so nothing could open one anyway).
    const std::string exe = "env -u DISPLAY XDG_CONFIG_HOME=" + (dir / "config").string() + " " HANDDRIVE_EXE;
    const std::string drive = "drive --headless --track default --data-dir " HANDDRIVE_SOURCE_DIR " --input ";
    for (const std::string& command : {drive, std::string("play --input ")}) {
        const CliRun r = test::runCli(exe, command + "camera:7");
        EXPECT_NE(WEXITSTATUS(r.status), 0) << command << r.output;
        EXPECT_EQ(countLines(r.output), 1) << command << r.output;
        EXPECT_EQ(linesNaming(r.output, "camera:7"), 1) << command << r.output;
        const CliRun x = test::runCli(exe, command + "camera:x");
        EXPECT_EQ(WEXITSTATUS(x.status), 2) << command << x.output;
        EXPECT_EQ(countLines(x.output), 1) << command << x.output;
        EXPECT_EQ(linesNaming(x.output, "'camera:x': expected camera:N"), 1) << command << x.output;
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hd
