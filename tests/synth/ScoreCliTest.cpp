// End-to-end checks of handdrive-score: a perfect run scores zero error, bad input is one line.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/CliRun.h"

namespace {

using hd::test::CliRun;
using hd::test::countLines;

CliRun run(const std::string& exe, const std::string& args) { return hd::test::runCli(exe, args); }

class ScoreCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("handdrive_score_cli_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
        truth_ = (dir_ / "truth.csv").string();
        const CliRun r = run(HANDDRIVE_SYNTH_EXE, "--scenario cross_hands --size 320x240 --frames 30 --truth " + truth_);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
    std::string truth_;
};

TEST_F(ScoreCli, TruthAgainstItselfIsPerfect) {
    const CliRun r = run(HANDDRIVE_SCORE_EXE, "--truth " + truth_ + " --csv " + truth_ + " --name self --size 320x240");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(countLines(r.output), 2) << r.output;
    EXPECT_NE(r.output.find("self"), std::string::npos);
    EXPECT_NE(r.output.find("0.00"), std::string::npos) << r.output;
}

TEST_F(ScoreCli, BadInputIsOneLine) {
    const std::string garbage = (dir_ / "garbage.csv").string();
    std::ofstream(garbage) << "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg\n0,0,elbow,1,2,1,3,tracking,open,\n";
    for (const std::string& args : {"--truth " + truth_ + " --csv /nonexistent.csv", "--truth " + truth_ + " --csv " + garbage,
                                    "--truth " + truth_, "--truth " + truth_ + " --csv " + truth_ + " --size 12",
                                    "--truth " + truth_ + " --csv " + truth_ + " --name a --name b"}) {
        const CliRun r = run(HANDDRIVE_SCORE_EXE, args);
        EXPECT_NE(r.status, 0) << args;
        EXPECT_EQ(countLines(r.output), 1) << args << ": " << r.output;
    }
    const CliRun r = run(HANDDRIVE_SCORE_EXE, "--truth " + truth_ + " --csv " + garbage);
    EXPECT_NE(r.output.find("garbage.csv:2"), std::string::npos) << r.output;
}

}  // namespace
