// `--record-motion` and `handdrive replay` end to end, as a user runs them: a gesture drive from a
// video of a performed drive is recorded and replayed, and the replay's telemetry is the drive's,
// byte for byte. Then the recordings that go wrong: cut short, a damaged line, a wrong version, a
// NaN. Each damaged one plays up to the damage and says where it stopped, in one line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/PerformedDrive.h"
#include "common/CliRun.h"

namespace hd {
namespace {

using test::CliRun;
using test::countLines;
using test::handdrive;
using test::linesNaming;
using test::readAll;

CliRun replay(const std::filesystem::path& dir, const std::filesystem::path& file, const std::string& extra = "") {
    return handdrive(dir, "replay --headless --data-dir " HANDDRIVE_SOURCE_DIR " " + file.string() + " " + extra);
}

/// The recording with line `lineNo` (1-based) replaced by `with`.
std::string withLine(const std::string& text, int lineNo, const std::string& with) {
    std::size_t start = 0;
    for (int i = 1; i < lineNo; ++i) start = text.find('\n', start) + 1;
    const std::size_t end = text.find('\n', start);
    return text.substr(0, start) + with + text.substr(end);
}

/// The 1-based number of the first line starting with `prefix` at or after line `from`.
int lineStarting(const std::string& text, const std::string& prefix, int from = 1) {
    int n = 1;
    for (std::size_t p = 0; p < text.size(); p = text.find('\n', p) + 1, ++n) {
        if (n >= from && text.compare(p, prefix.size(), prefix) == 0) return n;
        if (text.find('\n', p) == std::string::npos) break;
    }
    return 0;
}

class Replay : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new std::filesystem::path(test::tempDir("replay"));
        const auto video = test::performedVideo(*dir_, "--autopilot", 8.0);
        const CliRun d = test::driveInput(*dir_, video.string(),
                                          "--telemetry " + (*dir_ / "live.csv").string() + " --record-motion " + (*dir_ / "drive.rec").string());
        ASSERT_EQ(d.status, 0) << d.output;
        ASSERT_EQ(linesNaming(d.output, "recorded 271 motion frames"), 1) << d.output;
    }
    static void TearDownTestSuite() {
        std::filesystem::remove_all(*dir_);
        delete dir_;
    }
    static std::filesystem::path* dir_;
};
std::filesystem::path* Replay::dir_ = nullptr;

TEST_F(Replay, AGestureDriveFromAVideoReplaysByteForByte) {
    const auto out = *dir_ / "replayed.csv";
    const CliRun r = replay(*dir_, *dir_ / "drive.rec", "--telemetry " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string live = readAll(*dir_ / "live.csv"), replayed = readAll(out);
    ASSERT_GT(live.size(), 100000u);
    EXPECT_TRUE(live == replayed) << "the replay's telemetry differs from the recorded drive's";
    EXPECT_EQ(linesNaming(r.output, "stopped here"), 0) << r.output;
    EXPECT_EQ(linesNaming(r.output, "271 motion frames"), 1) << r.output;
}

TEST_F(Replay, ARecordingIsAlsoAPeerCar) {
    // The recording as its own ghost (--peer-replay takes a recording as well as telemetry): shown
    // 100 ms back, so 0.1 s behind at the end.
    const CliRun r = replay(*dir_, *dir_ / "drive.rec", "--peer-replay " + (*dir_ / "drive.rec").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(linesNaming(r.output, "replay: peer: lap 1, -0.1 s"), 1) << r.output;
}

TEST_F(Replay, ACutShortRecordingPlaysToTheCutAndSaysWhere) {
    const std::string text = readAll(*dir_ / "drive.rec");
    const auto cut = *dir_ / "cut.rec";
    std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() / 2);
    const auto out = *dir_ / "cut.csv";
    const CliRun r = replay(*dir_, cut, "--telemetry " + out.string());
    EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
    EXPECT_EQ(linesNaming(r.output, cut.string() + ": line "), 1) << r.output;
    EXPECT_EQ(linesNaming(r.output, "the line is cut short (no newline at its end) (stopped here, played "), 1) << r.output;
    // What was played is the live drive's beginning, byte for byte.
    const std::string live = readAll(*dir_ / "live.csv"), played = readAll(out);
    ASSERT_GT(played.size(), 1000u);
    EXPECT_LT(played.size(), live.size());
    EXPECT_EQ(live.substr(0, played.size()), played);
}

TEST_F(Replay, ADamagedLinePlaysUpToItAndSaysWhichLine) {
    const std::string text = readAll(*dir_ / "drive.rec");
    const int n = lineStarting(text, "controls,", 200);
    ASSERT_GT(n, 0);
    const auto bad = *dir_ / "damaged.rec";
    std::ofstream(bad, std::ios::binary) << withLine(text, n, "controls,9x7,0,0.5,0,0,forward");
    const CliRun r = replay(*dir_, bad);
    EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
    EXPECT_EQ(linesNaming(r.output, bad.string() + ": line " + std::to_string(n) + ": field 'tick': expected a whole number"), 1)
        << r.output;
    EXPECT_EQ(linesNaming(r.output, "(stopped here, played "), 1) << r.output;
}

TEST_F(Replay, ANaNIsRefusedAndNeverReachesTheSimulation) {
    const std::string text = readAll(*dir_ / "drive.rec");
    const int n = lineStarting(text, "controls,", 100);
    ASSERT_GT(n, 0);
    const auto bad = *dir_ / "nan.rec";
    std::ofstream(bad, std::ios::binary) << withLine(text, n, "controls,1000,nan,0.5,0,0,forward");
    const CliRun r = replay(*dir_, bad);
    EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
    EXPECT_EQ(linesNaming(r.output, "line " + std::to_string(n) + ": field 'steer': expected a finite number in -1..1, got 'nan'"), 1)
        << r.output;
}

TEST_F(Replay, AnotherVersionOrNoRecordingPlaysNothing) {
    const std::string text = readAll(*dir_ / "drive.rec");
    const auto v2 = *dir_ / "v2.rec";
    std::ofstream(v2, std::ios::binary) << withLine(text, 1, "handdrive-motion-recording,2");
    const CliRun r = replay(*dir_, v2);
    EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_EQ(linesNaming(r.output, v2.string() + ": line 1: format version '2' is not supported (this build reads version 1)"), 1)
        << r.output;
    const CliRun m = replay(*dir_, *dir_ / "live.csv");
    EXPECT_EQ(WEXITSTATUS(m.status), 2) << m.output;
    EXPECT_EQ(countLines(m.output), 1) << m.output;
    EXPECT_EQ(linesNaming(m.output, "not a motion recording"), 1) << m.output;
    const CliRun missing = replay(*dir_, *dir_ / "no_such.rec");
    EXPECT_EQ(WEXITSTATUS(missing.status), 2) << missing.output;
    EXPECT_EQ(countLines(missing.output), 1) << missing.output;
}

}  // namespace
}  // namespace hd
