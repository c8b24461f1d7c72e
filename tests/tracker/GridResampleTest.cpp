// resizeNearest must pick exactly the pixels cv::resize(INTER_NEAREST) picks: the tracker's
// results depend on every cell.
#include "tracker/GridResample.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hd {
namespace {

TEST(GridResample, MatchesOpenCvNearest) {
    cv::Mat frame(480, 640, CV_8UC3);
    cv::randu(frame, 0, 256);
    int cases = 0;
    for (const cv::Rect roi : {cv::Rect(0, 0, 640, 480), cv::Rect(101, 57, 131, 131), cv::Rect(300, 200, 41, 40),
                               cv::Rect(5, 5, 17, 23), cv::Rect(600, 400, 40, 80), cv::Rect(0, 0, 2, 2)})
        for (const cv::Size size : {cv::Size(40, 40), cv::Size(24, 24), cv::Size(13, 31), cv::Size(2, 2), cv::Size(40, 17)}) {
            cv::Mat want, got;
            cv::resize(frame(roi), want, size, 0, 0, cv::INTER_NEAREST);
            resizeNearest(frame(roi), got, size);
            ASSERT_EQ(got.size(), size);
            ASSERT_EQ(got.type(), CV_8UC3);
            EXPECT_EQ(cv::norm(want, got, cv::NORM_INF), 0.0) << roi << " -> " << size;
            ++cases;
        }
    EXPECT_EQ(cases, 30);
    cv::Mat grey(100, 100, CV_8UC1), want, got;
    cv::randu(grey, 0, 256);
    cv::resize(grey, want, cv::Size(37, 29), 0, 0, cv::INTER_NEAREST);
    resizeNearest(grey, got, cv::Size(37, 29));
    EXPECT_EQ(cv::norm(want, got, cv::NORM_INF), 0.0);
    for (const int type : {CV_8UC2, CV_8UC4}) {  // each pixel size has its own copy loop
        cv::Mat m(90, 120, type);
        cv::randu(m, 0, 256);
        cv::resize(m, want, cv::Size(33, 21), 0, 0, cv::INTER_NEAREST);
        resizeNearest(m, got, cv::Size(33, 21));
        ASSERT_EQ(got.type(), type);
        EXPECT_EQ(cv::norm(want, got, cv::NORM_INF), 0.0) << type;
    }
}

}  // namespace
}  // namespace hd
