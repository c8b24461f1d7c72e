// The generator performing a given drive (`handdrive-synth --perform`): the telemetry reader (exact
// unit tests, every error a single line naming the file, the line and the column), the performer
// (DriverIntent + DriverHands on a recorded drive), and the command line end to end on an
// autopilot drive made by `handdrive drive --autopilot`.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/CliRun.h"
#include "input/KeyboardDriver.h"
#include "tools/synth/PerformedDrive.h"
#include "tools/synth/TelemetryCsv.h"
#include "tracker/MotionCsv.h"

namespace hd::synth {
namespace {

using hd::test::CliRun;
using hd::test::countLines;

constexpr const char* kHeader = "t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,gear,lap,lap_time_s,on_track\n";

std::expected<std::vector<TelemetrySample>, std::string> parse(const std::string& text) {
    std::istringstream in(text);
    return parseTelemetryCsv(in, "drive.csv");
}

void expectOneLineError(const std::string& text, const std::string& mustContain) {
    const auto r = parse(text);
    ASSERT_FALSE(r.has_value()) << "accepted: " << text;
    EXPECT_NE(r.error().find(mustContain), std::string::npos) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
    EXPECT_EQ(r.error().rfind("drive.csv", 0), 0u) << r.error();
}

TEST(TelemetryCsv, ReadsWhatDriveWrites) {
    const auto r = parse(std::string(kHeader) +
                         "0.0000,0,0.55,-8,0,0.000,0.0000,0.0000,0.0000,none,1,0,0.0000,1\n"
                         "0.5000,0,0.55,-7,0,36.000,-0.2500,1.0000,0.0000,forward,1,0,0.5000,1\r\n"
                         "1.0000,0,0.55,-6,0,-7.200,0.1000,0.3000,0.0000,none,-1,0,1.0000,1\n");
    ASSERT_TRUE(r.has_value()) << r.error();
    ASSERT_EQ(r->size(), 3u);
    EXPECT_DOUBLE_EQ((*r)[1].timeS, 0.5);
    EXPECT_FLOAT_EQ((*r)[1].speedMps, 10.0f);
    EXPECT_FLOAT_EQ((*r)[1].controls.steer, -0.25f);
    EXPECT_FLOAT_EQ((*r)[1].controls.throttle, 1.0f);
    EXPECT_EQ((*r)[1].controls.zone, PedalZone::Forward);
    EXPECT_FALSE((*r)[1].controls.reverse);
    EXPECT_FLOAT_EQ((*r)[2].speedMps, -2.0f);
    EXPECT_TRUE((*r)[2].controls.reverse);  // gear -1
}

TEST(TelemetryCsv, ColumnsAreFoundByName) {
    const auto r = parse("zone,steer,brake,throttle,speed_kmh,t\nbrake,0.5,1,0,3.6,2\n");
    ASSERT_TRUE(r.has_value()) << r.error();
    EXPECT_DOUBLE_EQ((*r)[0].timeS, 2.0);
    EXPECT_FLOAT_EQ((*r)[0].speedMps, 1.0f);
    EXPECT_EQ((*r)[0].controls.zone, PedalZone::Brake);
}

TEST(TelemetryCsv, ErrorsNameTheFileLineAndColumn) {
    expectOneLineError("", "drive.csv: empty");
    expectOneLineError("\n", "drive.csv: empty");
    expectOneLineError(kHeader, "drive.csv: no rows after the header");
    expectOneLineError("t,x,speed_kmh,throttle,brake,zone\n0,0,0,0,0,none\n", "drive.csv:1: no 'steer' column");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0,0,none,1,0,0,1\n0.1,0,0,0,0,abc,0,0,0,none,1,0,0,1\n",
                       "drive.csv:3: column 6 (speed_kmh): 'abc' is not a number");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,nan,0,0,none,1,0,0,1\n",
                       "drive.csv:2: column 7 (steer): 'nan': expected a finite number");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,inf,0,none,1,0,0,1\n", "drive.csv:2: column 8 (throttle)");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0,,none,1,0,0,1\n",
                       "drive.csv:2: column 9 (brake) is empty");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0\n", "drive.csv:2: column 9 (brake) is missing");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0,0,sideways,1,0,0,1\n",
                       "drive.csv:2: column 10 (zone): 'sideways': expected none, forward");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0,0,none,x,0,0,1\n", "drive.csv:2: column 11 (gear)");
    expectOneLineError(std::string(kHeader) + "1,0,0,0,0,0,0,0,0,none,1,0,0,1\n0.5,0,0,0,0,0,0,0,0,none,1,0,0,1\n",
                       "drive.csv:3: column 1 (t): time 0.5 is before the previous row's");
}

// Issue 11: overflow, a repeated column and control characters inside a field.
TEST(TelemetryCsv, OverflowRepeatedColumnsAndControlCharactersAreOneLine) {
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,1e400,0,0,0,none,1,0,0,1\n",
                       "drive.csv:2: column 6 (speed_kmh): '1e400' does not fit a double (expected a finite number)");
    expectOneLineError("t,speed_kmh,steer,throttle,brake,zone,steer\n0,0,0,0,0,none,1\n",
                       "drive.csv:1: column 'steer' appears twice in the header (columns 3 and 7; expected each column once)");
    expectOneLineError(std::string(kHeader) + "0,0,0,0,0,0,0,0,0,no\rne,1,0,0,1\n", "column 10 (zone): 'no\\x0dne'");
}

// Found by tests/fuzz/telemetry_csv in its 10-minute run (now in its corpus as
// regression_float_overflow_1e40.csv): 1e40 km/h is a finite double but an infinite float.
TEST(TelemetryCsv, AValueThatDoesNotFitAFloatIsRefused) {
    expectOneLineError("t,speed_kmh,steer,throttle,brake,zone\n0,1e40,00,0,0,none\n",
                       "drive.csv:2: column 2 (speed_kmh): '1e40' does not fit a float (expected a finite number)");
    expectOneLineError("t,speed_kmh,steer,throttle,brake,zone\n0,0,-3.5e38,0,0,none\n", "column 3 (steer): '-3.5e38' does not fit a float");
    EXPECT_TRUE(parse("t,speed_kmh,steer,throttle,brake,zone\n1e300,0,0,0,0,none\n").has_value()) << "t is a double";
}

TEST(TelemetryCsv, MissingFileIsOneLine) {
    const auto r = readTelemetryCsv("/nonexistent/drive.csv");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().rfind("/nonexistent/drive.csv: cannot open", 0), 0u) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos);
}

TEST(TelemetryCsv, SampleAtInterpolatesAndHoldsTheZone) {
    std::vector<TelemetrySample> d(2);
    d[0].timeS = 1.0, d[0].controls.steer = 0.0f, d[0].controls.zone = PedalZone::Forward, d[0].speedMps = 10.0f;
    d[1].timeS = 2.0, d[1].controls.steer = 0.5f, d[1].controls.zone = PedalZone::Brake, d[1].speedMps = 20.0f;
    EXPECT_FLOAT_EQ(sampleAt(d, 0.0).controls.steer, 0.0f);  // before the first row: the first
    EXPECT_FLOAT_EQ(sampleAt(d, 1.5).controls.steer, 0.25f);
    EXPECT_FLOAT_EQ(sampleAt(d, 1.5).speedMps, 15.0f);
    EXPECT_EQ(sampleAt(d, 1.99).controls.zone, PedalZone::Forward);
    EXPECT_EQ(sampleAt(d, 2.0).controls.zone, PedalZone::Brake);
    EXPECT_FLOAT_EQ(sampleAt(d, 9.0).controls.steer, 0.5f);  // after the last: the last
}

TEST(PerformedDrive, RestsFirstThenShowsTheDrive) {
    std::vector<TelemetrySample> d(2);
    d[0].controls.throttle = 1.0f;  // accelerating from rest: Forward
    d[1].timeS = 4.0, d[1].controls.throttle = 1.0f, d[1].controls.steer = 0.5f, d[1].speedMps = 5.0f;
    PerformedDrive p(d);
    EXPECT_DOUBLE_EQ(p.durationS(), 5.0);
    const double fps = 30.0;
    for (int i = 0; i < 30; ++i) {
        const PerformedFrame& f = p.at(i / fps);
        EXPECT_EQ(f.intent.zone, PedalZone::Neutral) << i;
        EXPECT_EQ(f.command.wheelAngleDeg, 0.0) << i;
    }
    for (int i = 30; i <= 150; ++i) {
        const PerformedFrame& f = p.at(i / fps);
        EXPECT_NEAR(f.driveTimeS, i / fps - 1.0, 1e-12);
        EXPECT_EQ(f.intent.zone, PedalZone::Forward) << i;
    }
    // At the end the wheel is turned right, by what the lock at 5 m/s asks for.
    const GestureSettings g;
    const float lock = KeyboardDriver(g.speedLimit).lockAt(5.0f);
    const double want = steerToWheel(0.5f / lock, g.steering.wheel, g.steering.deadZoneRad) / kDegToRad;
    EXPECT_GT(p.at(151 / fps).command.wheelAngleDeg, 0.0);
    EXPECT_NEAR(p.at(152 / fps).command.wheelAngleDeg, want, 0.1 * want);
}

// --- the command line, end to end ------------------------------------------------------------------

std::filesystem::path tempDir(const std::string& name) {
    auto d = std::filesystem::temp_directory_path() / ("handdrive_perform_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

struct ControlsRow {
    long long frame = 0;
    double timeS = 0.0, wheelDeg = 0.0, depth = 0.0, steer = 0.0, throttle = 0.0, brake = 0.0;
    std::string zone;
};

std::vector<ControlsRow> readControls(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "frame,time_s,wheel_deg,zone,depth,steer,throttle,brake");
    std::vector<ControlsRow> rows;
    while (std::getline(in, line)) {
        ControlsRow r;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream f(line);
        f >> r.frame >> r.timeS >> r.wheelDeg >> r.zone >> r.depth >> r.steer >> r.throttle >> r.brake;
        EXPECT_FALSE(f.fail()) << line;
        rows.push_back(r);
    }
    return rows;
}

TEST(PerformCli, PerformsAnAutopilotDrive) {
    const auto dir = tempDir("autopilot");
    const auto telemetry = dir / "auto.csv", controls = dir / "controls.csv", video = dir / "drive.avi";
    // 30 s: the default circuit's first bend comes after a 16 s straight and a braking zone.
    const CliRun drive = hd::test::runCli(
        "XDG_CONFIG_HOME=" + dir.string() + " " HANDDRIVE_EXE,
        "drive --headless --autopilot --track default --duration 30 --data-dir " HANDDRIVE_SOURCE_DIR " --telemetry " +
            telemetry.string());
    ASSERT_EQ(drive.status, 0) << drive.output;
    const CliRun r =
        hd::test::runCli(HANDDRIVE_SYNTH_EXE, "--perform " + telemetry.string() + " --size 320x240 --out " +
                                                  video.string() + " --truth-controls " + controls.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_GT(std::filesystem::file_size(video), 100000u);
    const auto rows = readControls(controls);
    ASSERT_EQ(rows.size(), 30u * 30u + 30u + 1u);  // 1 s at rest + 30 s of drive, both ends included
    const auto drv = readTelemetryCsv(telemetry.string());
    ASSERT_TRUE(drv.has_value()) << drv.error();

    const GestureSettings g;
    const KeyboardDriver lock(g.speedLimit);
    double sq = 0.0;
    int compared = 0, turning = 0, sameSign = 0, brakeFrames = 0;
    for (const ControlsRow& c : rows) {
        const double driveT = c.timeS - 1.0;
        if (driveT < 0.0) {
            EXPECT_EQ(c.zone, "neutral") << c.frame;
            EXPECT_EQ(c.wheelDeg, 0.0) << c.frame;
            continue;
        }
        const TelemetrySample s = sampleAt(*drv, driveT);
        EXPECT_NEAR(c.steer, s.controls.steer, 1e-3) << c.frame;  // the controls it came from
        if (driveT > 0.4 && driveT < 15.0) {
            EXPECT_EQ(c.zone, "forward") << c.frame;  // accelerating from rest
        }
        brakeFrames += c.zone == "brake" ? 1 : 0;
        if (driveT < 0.5) continue;  // the hands are still catching up
        const float l = std::max(lock.lockAt(s.speedMps), 1e-3f);
        const double want =
            steerToWheel(std::clamp(s.controls.steer / l, -1.0f, 1.0f), g.steering.wheel, g.steering.deadZoneRad) /
            kDegToRad;
        sq += (c.wheelDeg - want) * (c.wheelDeg - want);
        ++compared;
        if (std::fabs(s.controls.steer) > 0.1) {
            ++turning;
            sameSign += (c.wheelDeg > 0.0) == (s.controls.steer > 0.0) ? 1 : 0;
        }
    }
    const double rms = std::sqrt(sq / std::max(compared, 1));
    std::printf(
        "perform: wheel angle vs steerToWheel(telemetry steer): RMS %.2f deg over %d frames; %d of %d turning "
        "frames with the right sign; %d frames in Brake\n",
        rms, compared, sameSign, turning, brakeFrames);
    EXPECT_LT(rms, 5.0);
    EXPECT_GT(turning, 60);  // the bend at 21..27 s
    EXPECT_GE(sameSign, turning * 95 / 100);
    EXPECT_GT(brakeFrames, 15);  // the braking zone before the bend
    // --reach stretches the performing person's arms too: the same palms, larger hands.
    const auto plainTruth = dir / "plain.csv", reachTruth = dir / "reach.csv";
    ASSERT_EQ(hd::test::runCli(HANDDRIVE_SYNTH_EXE, "--perform " + telemetry.string() +
                                                        " --size 320x240 --frames 3 --truth " + plainTruth.string())
                  .status,
              0);
    ASSERT_EQ(hd::test::runCli(HANDDRIVE_SYNTH_EXE, "--perform " + telemetry.string() +
                                                        " --size 320x240 --frames 3 --reach 1 --truth " + reachTruth.string())
                  .status,
              0);
    const auto plainRows = hd::readMotionCsv(plainTruth.string()), reachRows = hd::readMotionCsv(reachTruth.string());
    ASSERT_TRUE(plainRows && reachRows);
    ASSERT_EQ(reachRows->size(), 3u);
    EXPECT_FLOAT_EQ((*reachRows)[0][hd::PartId::RightHand].x, (*plainRows)[0][hd::PartId::RightHand].x);
    EXPECT_GT((*reachRows)[0][hd::PartId::RightHand].radius, (*plainRows)[0][hd::PartId::RightHand].radius);
    std::filesystem::remove_all(dir);
}

TEST(PerformCli, BadTelemetryIsOneLine) {
    const auto dir = tempDir("bad");
    const auto bad = dir / "bad.csv";
    std::ofstream(bad) << kHeader << "0,0,0,0,0,0,0,0,0,none,1,0,0,1\n0.1,0,0,0,0,0,nan,0,0,none,1,0,0,1\n";
    const CliRun r = hd::test::runCli(HANDDRIVE_SYNTH_EXE,
                                      "--perform " + bad.string() + " --truth-controls " + (dir / "c.csv").string());
    EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ":3: column 7 (steer)"), std::string::npos) << r.output;
    const CliRun missing = hd::test::runCli(
        HANDDRIVE_SYNTH_EXE, "--perform " + (dir / "none.csv").string() + " --out " + (dir / "v.avi").string());
    EXPECT_EQ(WEXITSTATUS(missing.status), 2) << missing.output;
    EXPECT_EQ(countLines(missing.output), 1) << missing.output;
    EXPECT_NE(missing.output.find("none.csv: cannot open"), std::string::npos) << missing.output;
    const CliRun noPerform =
        hd::test::runCli(HANDDRIVE_SYNTH_EXE, "--scenario steering --truth-controls " + (dir / "c.csv").string());
    EXPECT_EQ(WEXITSTATUS(noPerform.status), 2) << noPerform.output;
    EXPECT_EQ(countLines(noPerform.output), 1) << noPerform.output;
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hd::synth
