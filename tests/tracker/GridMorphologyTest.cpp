// GridMorphology must give exactly what OpenCV gives (the tracker's results depend on it cell by
// cell), on random masks of the sizes the tracker samples, borders included.
#include "tracker/GridMorphology.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hd {
namespace {

cv::Mat randomMask(int rows, int cols, double density, std::uint64_t seed) {
    cv::RNG rng(seed);
    cv::Mat m(rows, cols, CV_8UC1);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) m.at<std::uint8_t>(y, x) = rng.uniform(0.0, 1.0) < density ? 255 : 0;
    return m;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

TEST(GridMorphology, MatchesOpenCvOnRandomMasks) {
    int cases = 0;
    // 64 columns or rows is the widest grid done on bit rows; 65 and 70 take the byte passes.
    for (const cv::Size size : {cv::Size(40, 40), cv::Size(24, 17), cv::Size(2, 2), cv::Size(1, 7), cv::Size(33, 40),
                                cv::Size(64, 64), cv::Size(63, 9), cv::Size(65, 12), cv::Size(9, 70)})
        for (const double density : {0.1, 0.5, 0.9})
            for (std::uint64_t seed = 1; seed <= 3; ++seed) {
                const cv::Mat m = randomMask(size.height, size.width, density, seed);
                cv::Mat want, got;
                for (const int k : {1, 3, 5}) {
                    const cv::Mat rect = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
                    cv::erode(m, want, rect);
                    erodeRect(m, got, k, k);
                    EXPECT_TRUE(same(want, got)) << "erode " << k << " " << size << " " << density;
                    cv::dilate(m, want, rect);
                    dilateRect(m, got, k, k);
                    EXPECT_TRUE(same(want, got)) << "dilate " << k << " " << size << " " << density;
                }
                cv::morphologyEx(m, want, cv::MORPH_OPEN, cv::Mat());
                openSquare(m, got, 3);
                EXPECT_TRUE(same(want, got)) << "open3 " << size << " " << density;
                cv::morphologyEx(m, want, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
                openEllipse5(m, got);
                EXPECT_TRUE(same(want, got)) << "open ellipse " << size << " " << density;
                cv::morphologyEx(m, want, cv::MORPH_GRADIENT, cv::Mat());
                gradient3(m, got);
                EXPECT_TRUE(same(want, got)) << "gradient " << size << " " << density;
                ++cases;
            }
    EXPECT_EQ(cases, 81);
}

TEST(GridMorphology, InPlaceIsAllowed) {
    const cv::Mat m = randomMask(40, 40, 0.6, 7);
    cv::Mat want, inPlace = m.clone();
    cv::morphologyEx(m, want, cv::MORPH_OPEN, cv::Mat());
    openSquare(inPlace, inPlace, 3);
    EXPECT_TRUE(same(want, inPlace));
    cv::Mat e = m.clone();
    erodeRect(e, e, 3, 3);
    cv::erode(m, want, cv::Mat());
    EXPECT_TRUE(same(want, e));
}

TEST(GridMorphology, OpeningRemovesASpeckAndKeepsABlock) {
    cv::Mat m = cv::Mat::zeros(20, 20, CV_8UC1);
    m.at<std::uint8_t>(2, 2) = 255;                      // a speck
    m(cv::Rect(8, 8, 6, 6)).setTo(255);                  // a block
    cv::Mat out;
    openSquare(m, out, 3);
    EXPECT_EQ(out.at<std::uint8_t>(2, 2), 0);
    EXPECT_EQ(cv::countNonZero(out), 36);
}

}  // namespace
}  // namespace hd
