#include <gtest/gtest.h>

#include <string>

#include <opencv2/core.hpp>

#include "tracker/OpenCvError.h"

namespace hd {
namespace {

// OpenCV's own text ends with a newline; the tracker's and FrameSource's messages quote it, and an
// error is one line.
TEST(OpenCvErrorText, ARealOpenCvErrorBecomesOneLineAndKeepsItsText) {
    cv::Mat a(2, 2, CV_8UC1, cv::Scalar(1)), b(3, 3, CV_8UC1, cv::Scalar(1)), sum;
    try {
        cv::add(a, b, sum);
        FAIL() << "adding a 2x2 and a 3x3 matrix should throw";
    } catch (const cv::Exception& e) {
        const std::string what = e.what();
        ASSERT_FALSE(what.empty());
        EXPECT_EQ(what.back(), '\n') << what;  // why the helper exists
        const std::string text = openCvErrorText(e);
        EXPECT_EQ(text.find_first_of("\r\n"), std::string::npos) << text;
        EXPECT_NE(text.back(), ' ') << text;
        EXPECT_NE(text.find(e.err), std::string::npos) << text;
        EXPECT_NE(text.find(e.func), std::string::npos) << text;
    }
}

// A text of several lines (OpenCV puts each after "> " on a line of its own) stays one line, every
// part of it kept.
TEST(OpenCvErrorText, ControlCharactersInTheQuotedTextBecomeSpaces) {
    const cv::Exception e(cv::Error::StsBadArg, "bad\r\nvalue\t'x'", "f", "file.cpp", 1);
    const std::string text = openCvErrorText(e);
    EXPECT_EQ(text.find_first_of("\r\n\t"), std::string::npos) << text;
    EXPECT_NE(text.find("bad"), std::string::npos) << text;
    EXPECT_NE(text.find("value 'x'"), std::string::npos) << text;
    EXPECT_NE(text.find("in function 'f'"), std::string::npos) << text;
}

}  // namespace
}  // namespace hd
