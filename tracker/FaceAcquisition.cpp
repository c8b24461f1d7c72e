#include "tracker/FaceAcquisition.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hd {

cv::Mat reducedYCrCb(const cv::Mat& img, int widthCells, const TrackerTuning& tuning) {
    const int gw = widthCells;
    const int gh = std::max(tuning.reducedFrameMinHeightCells,
                            static_cast<int>(std::lround(gw * static_cast<double>(img.rows) / img.cols)));
    cv::Mat cells, ycc;
    cv::resize(img, cells, cv::Size(gw, gh), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(cells, ycc, cv::COLOR_BGR2YCrCb);
    return ycc;
}

// A background/foreground ratio. Without a face: the band along the top and the two side bands of
// the upper 60 % (a driver sits in the middle, hands low). With a face: the whole frame but the
// face, the neck and the tracked hands; the hands and forearms not yet tracked are a few per cent
// of it, too little to outweigh the face's own share of their chroma, while a wall or a piece of
// furniture in a skin-like colour is far more common there than on the face.
void learnBackground(SkinModel& skin, const cv::Mat& ycc, float sx, float sy, const cv::Rect* faceRect,
                     const HandPair& hands, const TrackerTuning& tuning) {
    const int gw = ycc.cols, gh = ycc.rows;
    cv::Mat bg;
    if (!faceRect) {
        bg = cv::Mat::zeros(ycc.size(), CV_8UC1);
        const int band = std::max(tuning.bgMinBandCells, gw / tuning.bgSideBandDivisor);
        bg(cv::Rect(0, 0, gw, std::max(tuning.bgMinBandCells, gh / tuning.bgTopBandDivisor))).setTo(255);
        const int sideH = std::max(tuning.bgMinBandCells, gh * tuning.bgSideBandHeightTenths / 10);
        bg(cv::Rect(0, 0, band, sideH)).setTo(255);
        bg(cv::Rect(gw - band, 0, band, sideH)).setTo(255);
    } else {
        bg = cv::Mat(ycc.size(), CV_8UC1, cv::Scalar(255));
        const float fx = static_cast<float>(faceRect->x), fy = static_cast<float>(faceRect->y);
        const float fw = static_cast<float>(faceRect->width), fh = static_cast<float>(faceRect->height);
        const cv::Point c(static_cast<int>((fx + 0.5f * fw) / sx), static_cast<int>((fy + 0.5f * fh) / sy));
        cv::ellipse(bg, c,
                    cv::Size(static_cast<int>(tuning.bgFaceMaskScale * fw / sx) + 1,
                             static_cast<int>(tuning.bgFaceMaskScale * fh / sy) + 1),
                    0, 0, 360, 0, cv::FILLED);
        // The neck, below the face.
        cv::rectangle(bg, cv::Point(static_cast<int>((fx + tuning.bgNeckLeft * fw) / sx), c.y),
                      cv::Point(static_cast<int>((fx + tuning.bgNeckRight * fw) / sx),
                                static_cast<int>((fy + tuning.bgNeckBottom * fh) / sy)),
                      0, cv::FILLED);
    }
    for (const HandTrack& h : hands)
        if (h.active)
            cv::circle(bg, cv::Point(static_cast<int>(h.pos.x / sx), static_cast<int>(h.pos.y / sy)),
                       static_cast<int>(tuning.bgHandMaskR1 * h.r / sx) + 1, 0, cv::FILLED);
    skin.setBackground(ycc, bg);
}

std::vector<cv::Rect> faceCandidatesFromSkin(const cv::Mat& img, SkinModel& skin, int skinThreshold,
                                             const HandPair& hands, const TrackerTuning& tuning) {
    const int gw = tuning.reducedFrameWidthCells;
    cv::Mat ycc = reducedYCrCb(img, gw, tuning), prob, mask;
    const int gh = ycc.rows;
    if (!skin.learned())
        learnBackground(skin, ycc, static_cast<float>(img.cols) / static_cast<float>(gw),
                        static_cast<float>(img.rows) / static_cast<float>(gh), nullptr, hands, tuning);
    skin.backProject(ycc, prob);
    cv::threshold(prob, mask, skinThreshold * tuning.faceSkinThresholdScale, 255, cv::THRESH_BINARY);
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat());
    cv::Mat labels, stats, cents;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8, CV_32S);
    std::vector<int> blobs;
    for (int k = 1; k < n; ++k) {
        const int area = stats.at<int>(k, cv::CC_STAT_AREA);
        const int w = stats.at<int>(k, cv::CC_STAT_WIDTH);
        if (area < gw * gh / tuning.minFaceBlobAreaDivisor || w < tuning.minFaceBlobWidthCells) continue;
        // A face is a small part of a driver's frame: a blob as wide as half the frame or
        // covering a sixth of it is the wall or the furniture, not a face.
        if (w > gw / tuning.maxFaceBlobWidthDivisor || area > gw * gh / tuning.maxFaceBlobAreaDivisor ||
            stats.at<int>(k, cv::CC_STAT_HEIGHT) > gh * tuning.maxFaceBlobHeightThirds / 3)
            continue;
        blobs.push_back(k);
    }
    // Topmost first (the order of the label number breaks ties, as the single pick did).
    std::stable_sort(blobs.begin(), blobs.end(), [&](int a, int b) {
        return stats.at<int>(a, cv::CC_STAT_TOP) < stats.at<int>(b, cv::CC_STAT_TOP);
    });
    if (static_cast<int>(blobs.size()) > tuning.maxFaceCandidates) blobs.resize(static_cast<std::size_t>(tuning.maxFaceCandidates));
    std::vector<cv::Rect> out;
    const double sx = static_cast<double>(img.cols) / gw, sy = static_cast<double>(img.rows) / gh;
    for (const int best : blobs) {
        // Width of the blob's top part (the face; the neck below is narrower).
        const int top = stats.at<int>(best, cv::CC_STAT_TOP);
        int maxW = 0, sumX = 0, cnt = 0;
        for (int y = top; y < std::min(gh, top + gh / tuning.faceTopRowsDivisor); ++y) {
            int minX = gw, maxX = -1;
            for (int x = 0; x < gw; ++x)
                if (labels.at<int>(y, x) == best) {
                    minX = std::min(minX, x);
                    maxX = std::max(maxX, x);
                    sumX += x;
                    ++cnt;
                }
            if (maxX >= minX) maxW = std::max(maxW, maxX - minX + 1);
        }
        if (cnt == 0 || maxW < tuning.minFaceTopWidthCells) continue;
        const double halfW = 0.5 * maxW * sx;
        const double cx = (static_cast<double>(sumX) / cnt + 0.5) * sx;
        const double h = tuning.faceHeightPerWidth * halfW;
        const cv::Rect r = cv::Rect(static_cast<int>(cx - halfW), static_cast<int>(top * sy), static_cast<int>(2 * halfW),
                                    static_cast<int>(h)) &
                           cv::Rect(0, 0, img.cols, img.rows);
        if (!r.empty()) out.push_back(r);
    }
    return out;
}

bool blobAgreesWithFace(cv::Rect blob, cv::Rect face, const TrackerTuning& tuning) {
    const double cxF = face.x + 0.5 * face.width, cxB = blob.x + 0.5 * blob.width;
    return face.width >= static_cast<double>(tuning.verifyKeepBlobWidthShare) * blob.width &&
           std::abs(cxF - cxB) <= static_cast<double>(tuning.verifyKeepBlobOffsetShare) * blob.width;
}

bool hasEyeFeatures(const cv::Mat& img, cv::Rect face, const TrackerTuning& tuning) {
    const cv::Rect r = face & cv::Rect(0, 0, img.cols, img.rows);
    if (r.width < 4 || r.height < 4 || img.type() != CV_8UC3) return false;
    const int gw = tuning.eyeCheckGridCells;
    const int gh = std::max(4, static_cast<int>(std::lround(gw * static_cast<double>(r.height) / r.width)));
    cv::Mat cells, grey;
    cv::resize(img(r), cells, cv::Size(gw, gh), 0, 0, r.width >= gw ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::cvtColor(cells, grey, cv::COLOR_BGR2GRAY);
    // The face's own brightness: the median of the grid (skin is most of a face).
    std::vector<std::uint8_t> values(grey.begin<std::uint8_t>(), grey.end<std::uint8_t>());
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    const float dark = tuning.eyeCheckDarkFraction * static_cast<float>(values[values.size() / 2]);
    // Rows of the upper part that cross both eyes: dark on the left and on the right of the
    // middle, and light in the middle (the bridge of the nose). A hair fringe or the edge of a
    // darker patch above is dark across; the edge of one beside it is dark on one side only; a
    // flat patch is dark nowhere.
    const int y1 = static_cast<int>(tuning.eyeCheckBandBottom * static_cast<float>(gh));
    const int xo = static_cast<int>(tuning.eyeCheckSideOuter * static_cast<float>(gw));
    const int xi = static_cast<int>(tuning.eyeCheckSideInner * static_cast<float>(gw));
    int rows = 0;
    for (int y = 0; y < std::min(y1, gh); ++y) {
        const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
        auto anyDark = [&](int from, int to) {
            for (int x = from; x < to; ++x)
                if (static_cast<float>(row[x]) < dark) return true;
            return false;
        };
        if (anyDark(xo, xi) && anyDark(gw - xi, gw - xo) && !anyDark(xi, gw - xi)) ++rows;
    }
    return rows >= tuning.eyeCheckMinRows;
}

}  // namespace hd
