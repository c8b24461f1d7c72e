#include "tracker/SearchWindow.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "tracker/GridMorphology.h"
#include "tracker/GridResample.h"

namespace hd {

void sampleWindow(SearchWindow& w, const cv::Mat& bgr, const SkinModel& skin, cv::Point2f centre, float half, int grid,
                  int skinThreshold, Edges edges, const TrackerTuning& tuning, bool palmCore) {
    w.skin.release();
    w.edge.release();
    w.core.release();
    half = std::max(half, tuning.minWindowHalfPx);
    const cv::Rect want(static_cast<int>(std::floor(centre.x - half)), static_cast<int>(std::floor(centre.y - half)),
                        static_cast<int>(std::ceil(2 * half)) + 1, static_cast<int>(std::ceil(2 * half)) + 1);
    const cv::Rect r = want & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (r.width < 2 || r.height < 2) return;
    const float cell = 2.0f * half / static_cast<float>(grid);
    const cv::Size size(std::clamp(static_cast<int>(std::lround(static_cast<float>(r.width) / cell)), 2, grid),
                        std::clamp(static_cast<int>(std::lround(static_cast<float>(r.height) / cell)), 2, grid));
    // Nearest-neighbour: each grid cell reads one source pixel, so the cost is that of the grid,
    // whatever the frame size.
    resizeNearest(bgr(r), w.bgrCells, size);
    cv::cvtColor(w.bgrCells, w.ycc, cv::COLOR_BGR2YCrCb);
    w.roi = r;
    w.cellX = static_cast<float>(r.width) / static_cast<float>(size.width);
    w.cellY = static_cast<float>(r.height) / static_cast<float>(size.height);
    // Back-projection and threshold in one pass (a table look-up per cell).
    w.skinBuf.create(size, CV_8UC1);
    w.skin = w.skinBuf;
    const int thr = std::clamp(skinThreshold, 0, 255);
    for (int y = 0; y < size.height; ++y) {
        const cv::Vec3b* in = w.ycc.ptr<cv::Vec3b>(y);
        std::uint8_t* out = w.skin.ptr<std::uint8_t>(y);
        for (int x = 0; x < size.width; ++x) out[x] = skin.probability(in[x][0], in[x][1], in[x][2]) > thr ? 255 : 0;
    }
    // One opening removes isolated skin-coloured cells (noise, background specks).
    openSquare(w.skin, w.skin, tuning.skinOpeningCells);
    if (palmCore) {
        // The 5x5 ellipse removes fingers (about a quarter of the palm radius wide on the hand
        // grid) but keeps the palm and the forearm: the palm centre is what a hand's position means.
        openEllipse5(w.skin, w.coreBuf);
        w.core = w.coreBuf;
    } else {
        w.core = w.skin;
    }
    if (edges != Edges::None) {
        // Eq. 2's edge pixels: the contour of the (palm) skin region (morphological gradient).
        gradient3(w.core, w.edgeBuf);
        w.edge = w.edgeBuf;
        if (edges == Edges::ContourAndLuma) {
            cv::Mat y, gx, gy, mag, dil;
            cv::extractChannel(w.ycc, y, 0);
            cv::Sobel(y, gx, CV_16S, 1, 0);
            cv::Sobel(y, gy, CV_16S, 0, 1);
            cv::convertScaleAbs(gx, gx);
            cv::convertScaleAbs(gy, gy);
            cv::addWeighted(gx, 0.5, gy, 0.5, 0, mag);
            dilateRect(w.skin, dil, tuning.lumaEdgeNearSkinCells, tuning.lumaEdgeNearSkinCells);
            cv::Mat strong = (mag > tuning.lumaEdgeMin) & dil;
            cv::bitwise_or(w.edge, strong, w.edge);
        }
    }
}

}  // namespace hd
