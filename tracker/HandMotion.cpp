#include "tracker/HandMotion.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracker/ChainModel.h"
#include "tracker/GridResample.h"

namespace hd {

namespace {

// Luma of `area` of the frame on a grid x grid grid (nearest neighbour): the cost does not grow
// with the frame.
void sampleLuma(const cv::Mat& img, cv::Rect area, int grid, cv::Mat& luma) {
    cv::Mat cells;
    resizeNearest(img(area), cells, cv::Size(grid, grid));
    cv::cvtColor(cells, luma, cv::COLOR_BGR2GRAY);
}

}  // namespace

// The corners are looked for only about the hand's disk, under half of the patch: in
// `hands_on_arms` the motion was a quarter of a frame's tracking, and the corner search over the
// whole patch 40 % of the motion. They are the same corners: the derivatives read the patch beyond
// the crop, and the crop keeps kCornerMarginCells clear of the disk for the 3x3 box of the corner
// measure and the 3x3 maximum about each corner.
std::vector<cv::Point2f> handCorners(const cv::Mat& luma, int radiusCells, const TrackerTuning& tuning) {
    constexpr int kCornerMarginCells = 4;
    const cv::Point centre(luma.cols / 2, luma.rows / 2);
    const int reach = radiusCells + kCornerMarginCells;
    const cv::Rect around = cv::Rect(centre.x - reach, centre.y - reach, 2 * reach + 1, 2 * reach + 1) &
                            cv::Rect(0, 0, luma.cols, luma.rows);
    std::vector<cv::Point2f> corners;
    if (around.empty()) return corners;
    cv::Mat mask = cv::Mat::zeros(around.size(), CV_8UC1);
    cv::circle(mask, centre - around.tl(), radiusCells, 255, cv::FILLED);
    cv::goodFeaturesToTrack(luma(around), corners, tuning.motionMaxCorners, tuning.motionCornerQuality,
                            tuning.motionCornerMinDistanceCells, mask);
    const cv::Point2f offset(static_cast<float>(around.x), static_cast<float>(around.y));
    for (cv::Point2f& p : corners) p += offset;
    return corners;
}

void keepMotionPatch(const cv::Mat& img, HandTrack& hand, const HandTrack& other, const TrackerTuning& tuning) {
    HandTrack& t = hand;
    const int grid = tuning.motionGridCells;
    t.motionLuma.release();
    if (!t.active || !other.active || !nearRings(t.pos, other.rings, tuning.motionKeepNearArmR1 * t.r)) return;
    const float half = tuning.motionPatchHalfR1 * t.r;
    const cv::Rect want(cvRound(t.pos.x - half), cvRound(t.pos.y - half), cvRound(2 * half), cvRound(2 * half));
    t.motionArea = want & cv::Rect(0, 0, img.cols, img.rows);
    if (t.motionArea != want || want.width < grid / 2) return;  // at the frame's edge, or tiny
    sampleLuma(img, t.motionArea, grid, t.motionLuma);
}

std::optional<cv::Point2f> handMotion(const cv::Mat& img, const HandTrack& hand, const TrackerTuning& tuning) {
    const HandTrack& t = hand;
    if (t.motionLuma.empty()) return std::nullopt;
    const int grid = tuning.motionGridCells;
    cv::Mat now;
    sampleLuma(img, t.motionArea, grid, now);
    const float cell = static_cast<float>(t.motionArea.width) / static_cast<float>(grid);
    std::vector<cv::Point2f> before = handCorners(t.motionLuma, cvRound(t.r / cell), tuning), after;
    if (before.size() < tuning.motionMinCorners) return std::nullopt;
    std::vector<std::uint8_t> ok;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(t.motionLuma, now, before, after, ok, err,
                             cv::Size(tuning.motionFlowWindowCells, tuning.motionFlowWindowCells),
                             tuning.motionFlowLevels);
    std::vector<float> dx, dy;
    for (std::size_t i = 0; i < before.size(); ++i)
        if (ok[i]) {
            dx.push_back(after[i].x - before[i].x);
            dy.push_back(after[i].y - before[i].y);
        }
    if (dx.size() < tuning.motionMinCorners) return std::nullopt;
    auto median = [](std::vector<float>& v) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    return cv::Point2f(median(dx), median(dy)) * cell;
}

}  // namespace hd
