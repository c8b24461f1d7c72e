// End-to-end checks of the handdrive-synth command line: it writes what it says, and bad input
// gives one clear line and a non-zero exit.

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/CliRun.h"

#include "tracker/MotionCsv.h"

namespace {

using hd::test::CliRun;
using hd::test::countLines;

CliRun run(const std::string& args) { return hd::test::runCli(HANDDRIVE_SYNTH_EXE, args); }

std::filesystem::path tempDir() {
    auto d = std::filesystem::temp_directory_path() / ("handdrive_synth_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

TEST(SynthCli, WritesVideoAndTruth) {
    const auto dir = tempDir();
    const auto video = dir / "clip.avi", truth = dir / "clip.csv";
    const CliRun r = run("--scenario cross_hands --size 160x120 --seed 2 --frames 12 --out " + video.string() + " --truth " +
                      truth.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_GT(std::filesystem::file_size(video), 1000u);
    const auto frames = hd::readMotionCsv(truth.string());
    ASSERT_TRUE(frames) << frames.error();
    EXPECT_EQ(frames->size(), 12u);
    std::filesystem::remove_all(dir);
}

TEST(SynthCli, VariationOptionsReachTheTruth) {
    // --mirrored puts the person's right hand on the image's right; --face-height shrinks the person.
    const auto dir = tempDir();
    const auto plain = dir / "plain.csv", varied = dir / "varied.csv";
    ASSERT_EQ(run("--scenario steering --size 320x240 --frames 3 --truth " + plain.string()).status, 0);
    const CliRun r = run("--scenario steering --size 320x240 --frames 3 --sleeve none --face-height 0.10 --mirrored "
                         "--background skin --truth " + varied.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto a = hd::readMotionCsv(plain.string()), b = hd::readMotionCsv(varied.string());
    ASSERT_TRUE(a && b);
    ASSERT_EQ(b->size(), 3u);
    const auto& pa = (*a)[0][hd::PartId::RightHand];
    const auto& pb = (*b)[0][hd::PartId::RightHand];
    EXPECT_LT(pa.x, 160.0f);
    EXPECT_GT(pb.x, 160.0f);
    EXPECT_LT(pb.radius, pa.radius);
    // --reach stretches the arms towards the camera: the same palms, larger hands.
    const auto reached = dir / "reached.csv";
    const CliRun rr = run("--scenario steering --size 320x240 --frames 3 --reach 1 --truth " + reached.string());
    ASSERT_EQ(rr.status, 0) << rr.output;
    const auto c = hd::readMotionCsv(reached.string());
    ASSERT_TRUE(c);
    EXPECT_FLOAT_EQ((*c)[0][hd::PartId::RightHand].x, pa.x);
    EXPECT_GT((*c)[0][hd::PartId::RightHand].radius, pa.radius);
    std::filesystem::remove_all(dir);
}

TEST(SynthCli, ContactSheetWithTruthMarks) {
    const auto dir = tempDir();
    const auto sheet = dir / "sheet.png";
    const CliRun r = run("--scenario hands_over_face --size 320x240 --frames 24 --draw-truth --sheet " + sheet.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_GT(std::filesystem::file_size(sheet), 1000u);
    const CliRun bad = run("--scenario steering --frames 2 --sheet /nonexistent/dir/s.png");
    EXPECT_NE(bad.status, 0);
    EXPECT_EQ(countLines(bad.output), 1) << bad.output;
    std::filesystem::remove_all(dir);
}

TEST(SynthCli, UnknownScenarioIsOneLine) {
    const CliRun r = run("--scenario juggling --truth /tmp/x.csv");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("unknown scenario 'juggling'"), std::string::npos) << r.output;
}

TEST(SynthCli, BadSizeIsOneLine) {
    for (const char* size : {"640", "640x", "axb", "100x100", "2000x1000"}) {
        const CliRun r = run(std::string("--scenario steering --size ") + size + " --truth /tmp/x.csv");
        EXPECT_NE(r.status, 0) << size;
        EXPECT_EQ(countLines(r.output), 1) << r.output;
        EXPECT_NE(r.output.find("size"), std::string::npos) << r.output;
    }
}

TEST(SynthCli, UnwritableOutputsAreOneLine) {
    CliRun r = run("--scenario steering --frames 2 --truth /nonexistent/dir/t.csv");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/dir/t.csv"), std::string::npos) << r.output;
    r = run("--scenario steering --frames 2 --out /nonexistent/dir/v.avi");
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/dir/v.avi"), std::string::npos) << r.output;
}

TEST(SynthCli, BadOptionValuesAreOneLine) {
    for (const char* args : {"--seed banana --truth /tmp/x.csv", "--background wood --truth /tmp/x.csv",
                             "--skin green --truth /tmp/x.csv",
                             "--sleeve rolled --truth /tmp/x.csv",
                             "--face-height 0.5 --truth /tmp/x.csv", "--reach 1.5 --truth /tmp/x.csv", "--frames 3",
                             "--bogus"}) {
        const CliRun r = run(args);
        EXPECT_NE(r.status, 0) << args;
        EXPECT_EQ(countLines(r.output), 1) << args << ": " << r.output;
    }
}

}  // namespace
