#include "tracker/MotionCsv.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hd {
namespace {

MotionFrame sampleFrame(std::int64_t index) {
    MotionFrame f;
    f.frameIndex = index;
    f.timeS = static_cast<double>(index) / 30.0;
    for (PartId id : kAllParts) f[id].part = id;
    f[PartId::RightHand] = {PartId::RightHand, TrackState::Tracking, 101.25f, 80.5f, 12.0f, 1.125f, 0.9f, HandShape::Fist, 0.0f};
    f[PartId::LeftHand] = {PartId::LeftHand, TrackState::Occluded, 210.0f, 95.75f, 11.5f, 0.875f, 0.2f, HandShape::Open, 0.0f};
    f[PartId::Face] = {PartId::Face, TrackState::Lost, 160.0f, 60.0f, 20.0f, 1.0f, 0.0f, HandShape::Unknown, -12.5f};
    return f;
}

TEST(MotionCsv, WriteThenReadRoundTrips) {
    std::stringstream ss;
    writeMotionCsvHeader(ss);
    writeMotionCsvRows(ss, sampleFrame(0));
    writeMotionCsvRows(ss, sampleFrame(1));
    auto frames = readMotionCsv(ss, "mem.csv");
    ASSERT_TRUE(frames.has_value()) << frames.error();
    ASSERT_EQ(frames->size(), 2u);
    const MotionFrame expected = sampleFrame(1);
    const MotionFrame& got = (*frames)[1];
    EXPECT_EQ(got.frameIndex, 1);
    EXPECT_NEAR(got.timeS, expected.timeS, 1e-6);
    for (PartId id : kAllParts) {
        EXPECT_EQ(got[id].state, expected[id].state);
        EXPECT_FLOAT_EQ(got[id].x, expected[id].x);
        EXPECT_FLOAT_EQ(got[id].y, expected[id].y);
        EXPECT_FLOAT_EQ(got[id].z, expected[id].z);
        EXPECT_FLOAT_EQ(got[id].radius, expected[id].radius);
    }
    EXPECT_EQ(got[PartId::RightHand].shape, HandShape::Fist);
    EXPECT_EQ(got[PartId::LeftHand].shape, HandShape::Open);
    EXPECT_FLOAT_EQ(got[PartId::Face].rollDeg, -12.5f);
}

TEST(MotionCsv, HeaderIsExactlyTheDocumentedOne) {
    std::stringstream ss;
    writeMotionCsvHeader(ss);
    EXPECT_EQ(ss.str(), "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg\n");
}

std::string errorOf(const std::string& text) {
    std::stringstream ss(text);
    auto r = readMotionCsv(ss, "bad.csv");
    return r ? std::string{} : r.error();
}

TEST(MotionCsv, BadInputGivesOneLineErrorWithFileAndLine) {
    const std::string header = std::string(kMotionCsvHeader) + "\n";
    EXPECT_NE(errorOf("").find("bad.csv: empty file"), std::string::npos);
    EXPECT_NE(errorOf("a,b,c\n").find("bad.csv:1: expected the header"), std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,right_hand,1,2\n").find("bad.csv:2: expected 10"), std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,elbow,1,2,1,3,tracking,open,\n").find("field 'part'"), std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,right_hand,x,2,1,3,tracking,open,\n").find("field 'x_px'"), std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,right_hand,1,2,1,3,flying,open,\n").find("field 'state'"), std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,face,1,2,1,3,tracking,open,0\n").find("field 'shape'"), std::string::npos);
    EXPECT_NE(errorOf(header + "1,0,face,1,2,1,3,tracking,,0\n0,0,face,1,2,1,3,tracking,,0\n").find("backwards"),
              std::string::npos);
    // Issue 11: from_chars reads "nan" and "inf"; they, and numbers that overflow, are refused.
    EXPECT_NE(errorOf(header + "0,nan,face,1,2,1,3,tracking,,0\n").find("bad.csv:2: field 'time_s': expected a finite number"),
              std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,face,inf,2,1,3,tracking,,0\n").find("bad.csv:2: field 'x_px': expected a finite number"),
              std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,face,1,2,1,1e400,tracking,,0\n").find("field 'radius_px': expected a finite number"),
              std::string::npos);
    EXPECT_NE(errorOf(header + "0,0,face,1,2,1,3,tracking,,-nan\n").find("field 'roll_deg'"), std::string::npos);
    // A second row for one part of one frame would silently replace the first.
    EXPECT_NE(errorOf(header + "0,0,face,1,2,1,3,tracking,,0\n0,0,right_hand,1,2,1,3,tracking,open,\n0,0,face,1,2,1,3,lost,,0\n")
                  .find("bad.csv:4: field 'part': a second face row for frame 0 (expected one row per part and frame)"),
              std::string::npos);
    EXPECT_EQ(errorOf(header + "0,0,face,1,2,1,3,tracking,,0\n1,0,face,1,2,1,3,tracking,,0\n"), "") << "one face per frame is fine";
    auto missing = readMotionCsv("/nonexistent/dir/x.csv");
    ASSERT_FALSE(missing.has_value());
    EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace hd
