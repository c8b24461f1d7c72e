// PartMeasurement: the competitors' distances and the palm prior, on windows drawn by hand.
#include "tracker/PartMeasurement.h"

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker/Centroid.h"
#include "tracker/SearchWindow.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

// A window of one pixel per cell over frame pixels (0, 0)-(w, h), skin and core where `skin` is
// set, edges on its contour.
SearchWindow windowOf(const cv::Mat& skin) {
    SearchWindow w;
    w.roi = cv::Rect(0, 0, skin.cols, skin.rows);
    w.skin = skin.clone();
    w.core = skin.clone();
    cv::Mat eroded;
    cv::erode(skin, eroded, cv::Mat());
    w.edge = skin - eroded;
    return w;
}

void expectSameMeasurement(const Measurement& a, const Measurement& b) {
    ASSERT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.p.x, b.p.x);
    EXPECT_EQ(a.p.y, b.p.y);
    EXPECT_EQ(a.area, b.area);
    EXPECT_EQ(a.fill, b.fill);
    EXPECT_EQ(a.ownFill, b.ownFill);
    EXPECT_EQ(a.palmRadiusCells, b.palmRadiusCells);
    EXPECT_EQ(a.palmCentre.x, b.palmCentre.x);
    EXPECT_EQ(a.palmCentre.y, b.palmCentre.y);
    EXPECT_EQ(cv::countNonZero(a.ownMask != b.ownMask), 0);
    EXPECT_EQ(cv::countNonZero(a.coreMask != b.coreMask), 0);
}

TEST(Competitor, DistanceToADiskAndToACapsule) {
    const Competitor disk{{10, 10}, 4};
    EXPECT_FALSE(disk.capsule());
    EXPECT_EQ(disk.dist2({13, 14}), 25.0f);
    const Competitor capsule{{0, 0}, 3, {10, 0}};
    ASSERT_TRUE(capsule.capsule());
    EXPECT_EQ(capsule.dist2({4, 3}), 9.0f);                            // beside the segment: to its nearest point
    EXPECT_EQ(capsule.dist2({-3, 4}), 25.0f);                          // beyond one end: to that end
    EXPECT_EQ(capsule.dist2({14, -3}), 25.0f);                         // and the other
    EXPECT_EQ(segmentDist2({13, 14}, {10, 10}, {0, 0}, 0.0f), 25.0f);  // a segment of no length is a point
}

// A competitor counts only where it is nearer (normalised) than the part itself, and the part
// counts cells out to maxD (the shape mask: shapeMaskReachR1): one farther away than that from
// every cell is the same as none, and one within it takes its cells.
TEST(PartMeasurement, ACompetitorOutOfReachChangesNothing) {
    cv::Mat skin = cv::Mat::zeros(80, 80, CV_8UC1);
    cv::circle(skin, {40, 40}, 9, 255, cv::FILLED);
    cv::rectangle(skin, cv::Point(40, 36), cv::Point(75, 44), 255, cv::FILLED);  // a forearm out to the right
    const SearchWindow w = windowOf(skin);
    const TrackerTuning tuning;
    const float r = 10;
    const Measurement alone = measurePart(w, {40, 40}, r, 1.3f, {}, 1.0f, 1.0f, 6, true, tuning, 1.0f);
    ASSERT_TRUE(alone.valid);
    // Near enough to the window to be measured (within maxD x competitorCullScale of its own
    // radius), but more than shapeMaskReachR1 of its own radius from every cell that counts.
    const std::vector<Competitor> outOfReach{{{4, 40}, 4}, {{40, 74}, 3, {60, 74}}};
    expectSameMeasurement(measurePart(w, {40, 40}, r, 1.3f, outOfReach, 1.0f, 1.0f, 6, true, tuning, 1.0f), alone);
    // The other forearm over this one's: it takes the cells it is nearer to.
    const std::vector<Competitor> over{{{62, 40}, 6, {75, 40}}};
    const Measurement shared = measurePart(w, {40, 40}, r, 1.3f, over, 1.0f, 1.0f, 6, true, tuning, 1.0f);
    ASSERT_TRUE(shared.valid);
    EXPECT_LT(cv::countNonZero(shared.ownMask), cv::countNonZero(alone.ownMask));
}

// The palm prior's distance transform runs on the palm cells' box: its peak is the peak of the
// transform of the whole window's palm cells.
TEST(PartMeasurement, ThePalmIsThePeakOfTheWholeWindowsTransform) {
    const TrackerTuning tuning;
    for (int k = 0; k < 12; ++k) {
        cv::Mat skin = cv::Mat::zeros(64, 64, CV_8UC1);
        const cv::Point c(20 + 2 * k, 26 + k);
        cv::ellipse(skin, c, cv::Size(7 + k % 3, 9), 15.0 * k, 0, 360, 255, cv::FILLED);
        cv::rectangle(skin, c + cv::Point(-2, -18), c + cv::Point(1 + k % 2, -8), 255, cv::FILLED);  // a finger
        if (k % 4 == 0) cv::rectangle(skin, cv::Point(0, c.y - 3), cv::Point(c.x, c.y + 3), 255, cv::FILLED);
        const SearchWindow w = windowOf(skin);
        const Measurement m = measurePart(w, cv::Point2f(c), 9, 1.3f, {}, 1.0f, 1.0f, 6, true, tuning, 1.0f);
        ASSERT_TRUE(m.valid) << k;
        ASSERT_GT(m.palmRadiusCells, 0.0f) << k;
        cv::Mat dt;
        cv::distanceTransform(m.coreMask, dt, cv::DIST_L2, 3);
        double maxV = 0;
        cv::minMaxLoc(dt, nullptr, &maxV);
        CentroidAccumulator peak;
        for (int j = 0; j < dt.rows; ++j)
            for (int i = 0; i < dt.cols; ++i)
                if (dt.at<float>(j, i) >= tuning.palmPeakFraction * static_cast<float>(maxV))
                    peak.add(w.fx(i), w.fy(j), dt.at<float>(j, i));
        EXPECT_EQ(m.palmRadiusCells, static_cast<float>(maxV)) << k;
        EXPECT_EQ(m.palmCentre.x, peak.result().p.x) << k;
        EXPECT_EQ(m.palmCentre.y, peak.result().p.y) << k;
    }
}

}  // namespace
}  // namespace hd
