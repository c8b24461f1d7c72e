// FrameSource: files, cameras, sizes; every failure is one line naming the source.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/videoio.hpp>

#include "tracker/FrameSource.h"

namespace hd {
namespace {

std::filesystem::path tmp(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("handdrive_fs_" + std::to_string(::getpid()) + "_" + name);
}

TEST(FrameSize, Parses) {
    EXPECT_EQ(*parseFrameSize("640x480"), cv::Size(640, 480));
    EXPECT_EQ(*parseFrameSize("320X240"), cv::Size(320, 240));
    for (const char* bad : {"", "640", "x480", "640x", "abcxdef", "640x480x3"}) {
        const auto r = parseFrameSize(bad);
        ASSERT_FALSE(r) << bad;
        EXPECT_NE(r.error().find("WxH"), std::string::npos) << r.error();
    }
    EXPECT_FALSE(parseFrameSize("-16x480"));
    EXPECT_NE(parseFrameSize("10x10").error().find("16..8192"), std::string::npos);
}

TEST(FrameSource, MissingFile) {
    const auto s = FrameSource::open("/nonexistent/video.avi");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("/nonexistent/video.avi"), std::string::npos);
    EXPECT_NE(s.error().find("no such video file"), std::string::npos);
}

TEST(FrameSource, CorruptFile) {
    const auto path = tmp("corrupt.avi");
    {
        std::ofstream f(path, std::ios::binary);
        f << "RIFF\x10\x00\x00\x00" "AVI garbage that is not a video at all";
        for (int i = 0; i < 200; ++i) f << static_cast<char>(i * 37);
    }
    const auto s = FrameSource::open(path.string());
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find(path.string()), std::string::npos);
    EXPECT_EQ(s.error().find('\n'), std::string::npos);
    std::filesystem::remove(path);
}

TEST(FrameSource, BadCameraSpecs) {
    for (const char* spec : {"camera:", "camera:x", "camera:-1"}) {
        const auto s = FrameSource::open(spec);
        ASSERT_FALSE(s) << spec;
        EXPECT_NE(s.error().find("camera:N"), std::string::npos) << s.error();
    }
}

TEST(FrameSource, CameraThatDoesNotExist) {
    const auto s = FrameSource::open("camera:97");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("camera:97"), std::string::npos);
}

TEST(FrameSource, ReadsAVideoToItsEndAndResizes) {
    const auto path = tmp("ok.avi");
    {
        cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(64, 48));
        ASSERT_TRUE(w.isOpened());
        for (int i = 0; i < 7; ++i) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 30, 100, 200)));
    }
    auto s = FrameSource::open(path.string(), cv::Size(32, 24));
    ASSERT_TRUE(s) << s.error();
    int n = 0;
    while (auto f = (*s)->next()) {
        EXPECT_EQ(f->index, n);
        EXPECT_EQ(f->image.size(), cv::Size(32, 24));
        EXPECT_NEAR(f->timeS, n / 25.0, 1e-9);
        ++n;
    }
    EXPECT_EQ(n, 7);
    EXPECT_TRUE((*s)->error().empty()) << (*s)->error();
    EXPECT_FALSE((*s)->next());  // stays at the end
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace hd
