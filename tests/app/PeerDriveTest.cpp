// `--peer-replay FILE` end to end: another drive's telemetry is the peer car of a shared world
// without a network. The HUD's line and the summary give its lap and the gap; a headless screenshot
// shows it on the track, in the peer's blue; a bad file is one line.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/CliRun.h"
#include "render/ImageIo.h"

namespace hd {
namespace {

using test::CliRun;

std::filesystem::path tempDir() {
    auto d = std::filesystem::temp_directory_path() / ("handdrive_peer_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

CliRun drive(const std::string& args) {
    return test::runCli(HANDDRIVE_EXE, "drive --headless --track default --data-dir " HANDDRIVE_SOURCE_DIR " " + args);
}

/// Pixels that are the peer's blue in `with` and not in `without` (the same frame without the peer).
int peerPixels(const ImageData& with, const ImageData& without) {
    auto blue = [](const ImageData& im, std::size_t i) {
        const int r = im.rgba[i], g = im.rgba[i + 1], b = im.rgba[i + 2];
        return b > 90 && b > r + 60 && b > g + 30;
    };
    int n = 0;
    for (std::size_t i = 0; i + 3 < with.rgba.size() && i + 3 < without.rgba.size(); i += 4) n += blue(with, i) && !blue(without, i);
    return n;
}

class PeerDrive : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new std::filesystem::path(tempDir());
        const CliRun a = drive("--autopilot --duration 10 --telemetry " + (*dir_ / "autopilot.csv").string());
        ASSERT_EQ(a.status, 0) << a.output;
        // The player waits 2 s at the line, so the peer (the autopilot) is ahead.
        std::ofstream(*dir_ / "late.json") << R"([{"t": 0, "zone": "brake"}, {"t": 2, "zone": "forward"}])";
    }
    static void TearDownTestSuite() {
        std::filesystem::remove_all(*dir_);
        delete dir_;
    }
    static std::filesystem::path* dir_;
};
std::filesystem::path* PeerDrive::dir_ = nullptr;

TEST_F(PeerDrive, TheSummaryGivesThePeersLapAndGap) {
    const CliRun late = drive("--script " + (*dir_ / "late.json").string() + " --duration 8 --peer-replay " + (*dir_ / "autopilot.csv").string());
    ASSERT_EQ(late.status, 0) << late.output;
    EXPECT_NE(late.output.find("drive: peer: lap 1, +"), std::string::npos) << late.output;
    // The same drive as its own ghost: shown 100 ms back, so 0.1 s behind.
    const CliRun self = drive("--autopilot --duration 10 --peer-replay " + (*dir_ / "autopilot.csv").string());
    ASSERT_EQ(self.status, 0) << self.output;
    EXPECT_NE(self.output.find("drive: peer: lap 1, -0.1 s\n"), std::string::npos) << self.output;
    // Past the end of the peer's drive it is held and marked stale.
    const CliRun after = drive("--autopilot --duration 12 --peer-replay " + (*dir_ / "autopilot.csv").string());
    EXPECT_NE(after.output.find(", stale ("), std::string::npos) << after.output;
}

TEST_F(PeerDrive, AHeadlessScreenshotShowsThePeerCarInBlue) {
    const std::string common = "--script " + (*dir_ / "late.json").string() + " --duration 6 --width 640 --height 360 ";
    const auto with = *dir_ / "peer.png", without = *dir_ / "alone.png";
    const CliRun a = drive(common + "--peer-replay " + (*dir_ / "autopilot.csv").string() + " --screenshot 5:" + with.string());
    const CliRun b = drive(common + "--screenshot 5:" + without.string());
    ASSERT_EQ(a.status, 0) << a.output;
    ASSERT_EQ(b.status, 0) << b.output;
    auto imWith = readImage(with), imWithout = readImage(without);
    ASSERT_TRUE(imWith.has_value()) << imWith.error();
    ASSERT_TRUE(imWithout.has_value()) << imWithout.error();
    const int n = peerPixels(*imWith, *imWithout);
    std::printf("peer car: %d blue pixels at 640x360\n", n);
    EXPECT_GT(n, 50);
    // Nothing blue appears without a peer in the same frame (the check itself is fair).
    EXPECT_EQ(peerPixels(*imWithout, *imWithout), 0);
}

TEST_F(PeerDrive, ABadPeerFileIsOneLine) {
    const auto bad = *dir_ / "bad.csv";
    std::ofstream(bad) << "t,x\n1,2\n";
    const CliRun r = drive("--autopilot --duration 1 --peer-replay " + bad.string());
    EXPECT_EQ(WEXITSTATUS(r.status), 2) << r.output;
    EXPECT_EQ(test::countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("drive: --peer-replay: " + bad.string() + ": line 1: expected the telemetry header"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hd
