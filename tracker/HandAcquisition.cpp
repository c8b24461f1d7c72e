#include "tracker/HandAcquisition.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "tracker/BodyAnchors.h"
#include "tracker/FaceAcquisition.h"
#include "tracker/GridMorphology.h"
#include "tracker/PointMath.h"

namespace hd {

namespace {

cv::Point2f cellCentre(int x, int y, float sx, float sy) {
    return {(static_cast<float>(x) + 0.5f) * sx, (static_cast<float>(y) + 0.5f) * sy};
}

// The cell of blob `k` (of `labels`, within its bounding box `bb`) nearest `target`, and the mean of
// its cells within `zonePx` of that cell; frame pixels (cells of sx by sy pixels).
std::pair<cv::Point2f, cv::Point2f> nearestCellAndZone(const cv::Mat& labels, int k, cv::Rect bb, float sx, float sy,
                                                       cv::Point2f target, float zonePx) {
    cv::Point2f nearest = target;
    float best = std::numeric_limits<float>::max();
    for (int y = bb.y; y < bb.y + bb.height; ++y)
        for (int x = bb.x; x < bb.x + bb.width; ++x)
            if (labels.at<int>(y, x) == k) {
                const cv::Point2f p = cellCentre(x, y, sx, sy);
                if (const float d = dist(p, target); d < best) {
                    best = d;
                    nearest = p;
                }
            }
    cv::Point2f sum(0, 0);
    int count = 0;
    for (int y = bb.y; y < bb.y + bb.height; ++y)
        for (int x = bb.x; x < bb.x + bb.width; ++x)
            if (labels.at<int>(y, x) == k) {
                const cv::Point2f p = cellCentre(x, y, sx, sy);
                if (dist(p, nearest) > zonePx) continue;
                sum += p;
                ++count;
            }
    return {nearest, count > 0 ? sum * (1.0f / static_cast<float>(count)) : nearest};
}

// The far end, along `down`, of a blob of `labels` other than `k` (its area `minArea` to `maxArea`
// cells, stats as connectedComponentsWithStats gives them) that starts within `gapPx` below `end`:
// a hand cut off its hanging arm by a watch band or a bracelet. Frame pixels (cells of sx by sy).
std::optional<cv::Point2f> handBeyondArmEnd(const cv::Mat& labels, const cv::Mat& stats, int k, cv::Point2f end,
                                            cv::Point2f down, float gapPx, float minArea, float maxArea, float sx,
                                            float sy) {
    std::optional<cv::Point2f> best;
    float bestGap = gapPx;
    for (int j = 1; j < stats.rows; ++j) {
        const float area = static_cast<float>(stats.at<int>(j, cv::CC_STAT_AREA));
        if (j == k || area < minArea || area > maxArea) continue;
        const cv::Rect bb(stats.at<int>(j, cv::CC_STAT_LEFT), stats.at<int>(j, cv::CC_STAT_TOP),
                          stats.at<int>(j, cv::CC_STAT_WIDTH), stats.at<int>(j, cv::CC_STAT_HEIGHT));
        float gap = std::numeric_limits<float>::max(), reach = -std::numeric_limits<float>::max();
        cv::Point2f farEnd;
        for (int y = bb.y; y < bb.y + bb.height; ++y)
            for (int x = bb.x; x < bb.x + bb.width; ++x) {
                if (labels.at<int>(y, x) != j) continue;
                const cv::Point2f p = cellCentre(x, y, sx, sy);
                if ((p - end).dot(down) > 0.0f) gap = std::min(gap, dist(p, end));
                if (const float along = (p - end).dot(down); along > reach) {
                    reach = along;
                    farEnd = p;
                }
            }
        if (gap <= bestGap) {
            bestGap = gap;
            best = farEnd;
        }
    }
    return best;
}

}  // namespace

float newHandRadius(const HandPair& hands, const FaceTrack& face, const TrackerTuning& tuning) {
    return hands[0].rCal > 0 ? hands[0].rCal : (hands[1].rCal > 0 ? hands[1].rCal : tuning.newHandFaceR * face.r);
}

// Seen on the real tuning set: a hand raised beside the face has its elbow below, nearer the lap,
// so the lap rule put the hand at the elbow. An elbow is not held above the shoulders with the hand
// hanging below it, so an end well above them is the hand. The other conditions keep the rule off
// what only looks like it in a skin-coloured room (the tuning set skin-s2): a patch cut by the
// frame's edges, a shelf lying across the picture, a patch beside the head.
bool isRaisedForearm(cv::Point2f upper, cv::Point2f lower, const FaceTrack& face, float handRadius, cv::Size frame,
                     float margin, const TrackerTuning& tuning) {
    const float shouldersY = face.pos.y + tuning.shoulderBelowFaceR * face.r;
    return dist(upper, lower) > tuning.raisedForearmMinR1 * handRadius &&
           upper.y < shouldersY - tuning.raisedHandAboveShouldersFaceR * face.r && lower.y > face.pos.y + face.r &&
           std::abs(lower.y - upper.y) > std::abs(lower.x - upper.x) && !endsAtSideOrTop(upper, frame, margin) &&
           lower.y < static_cast<float>(frame.height) - margin;
}

// Seen on the real tuning set (hagrid_rock_18e20af8): a person standing with the left arm hanging
// at the side, a short sleeve over the upper arm. The blob ran from the sleeve down to the wrist,
// and its upper end, at the elbow, lay nearer the lap than the hand did. An arm does not hang from
// its hand with the elbow below it, so the end under the elbow is the hand.
bool isHangingArm(cv::Point2f upper, cv::Point2f lower, cv::Point2f elbow, const FaceTrack& face, float handRadius,
                  cv::Size frame, float margin, const TrackerTuning& tuning) {
    return std::abs(lower.y - upper.y) > tuning.hangingArmSteepness * std::abs(lower.x - upper.x) &&
           dist(upper, lower) > tuning.hangingArmMinR1 * handRadius &&
           dist(upper, elbow) < tuning.armFromElbowFaceR * face.r &&
           lower.y < static_cast<float>(frame.height) - margin;
}

bool betterArmCandidate(const HandCandidate& a, const HandCandidate& b, float maxArmPx) {
    if (a.roomSized != b.roomSized) return !a.roomSized;
    const bool aFits = a.armLengthPx <= maxArmPx, bFits = b.armLengthPx <= maxArmPx;
    if (aFits != bFits) return aFits;
    return aFits && a.armLengthPx > b.armLengthPx;  // of two too long, the first in the order
}

cv::Size reducedFrameCells(cv::Size frame, float handRadius, const TrackerTuning& tuning) {
    const int gw =
        std::clamp(static_cast<int>(std::ceil(tuning.acquireMinCellsPerR1 * static_cast<float>(frame.width) /
                                              std::max(1.0f, handRadius))),
                   tuning.reducedFrameWidthCells, std::max(tuning.reducedFrameWidthCells, tuning.acquireMaxWidthCells));
    return {gw, std::max(tuning.reducedFrameMinHeightCells,
                         static_cast<int>(std::lround(gw * static_cast<double>(frame.height) / frame.width)))};
}

UnexplainedSkin unexplainedSkin(const cv::Mat& img, const FaceTrack& face, const HandPair& hands, const SkinModel& skin,
                                int skinThreshold, float handRadius, const std::array<UpperArm, 2>& upperArms,
                                const StaticBackground& statics, const TrackerTuning& tuning, int keepHand,
                                std::optional<cv::Rect> pixels) {
    const cv::Size grid = reducedFrameCells(img.size(), handRadius, tuning);
    UnexplainedSkin out;
    out.gridSize = grid;
    const float sx = static_cast<float>(img.cols) / static_cast<float>(grid.width),
                sy = static_cast<float>(img.rows) / static_cast<float>(grid.height);
    out.sx = sx;
    out.sy = sy;
    cv::Mat ycc, prob;
    if (!pixels) {
        ycc = reducedYCrCb(img, grid.width, tuning);
    } else {
        const cv::Point lo(std::max(0, static_cast<int>(static_cast<float>(pixels->x) / sx)),
                           std::max(0, static_cast<int>(static_cast<float>(pixels->y) / sy)));
        const cv::Point hi(std::min(grid.width, static_cast<int>(std::ceil(static_cast<float>(pixels->br().x) / sx))),
                           std::min(grid.height, static_cast<int>(std::ceil(static_cast<float>(pixels->br().y) / sy))));
        out.cells = cv::Rect(lo, hi);
        if (out.cells.empty()) return out;
        // The same pixels as the whole reduced frame samples (reducedYCrCb: nearest, as cv::resize
        // picks them), so a part is a crop of the whole. (resizeNearest of the part's pixels would
        // scale by the part's own size, and the cells would land on other pixels.)
        const double fx = static_cast<double>(img.cols) / grid.width, fy = static_cast<double>(img.rows) / grid.height;
        cv::Mat cells(out.cells.size(), CV_8UC3);
        for (int y = 0; y < cells.rows; ++y) {
            const cv::Vec3b* src = img.ptr<cv::Vec3b>(std::min(img.rows - 1, cvFloor((y + lo.y) * fy)));
            cv::Vec3b* dst = cells.ptr<cv::Vec3b>(y);
            for (int x = 0; x < cells.cols; ++x) dst[x] = src[std::min(img.cols - 1, cvFloor((x + lo.x) * fx))];
        }
        cv::cvtColor(cells, ycc, cv::COLOR_BGR2YCrCb);
    }
    if (!pixels) out.cells = cv::Rect(0, 0, ycc.cols, ycc.rows);
    cv::Mat& mask = out.mask;
    skin.backProject(ycc, prob);
    cv::threshold(prob, mask, skinThreshold, 255, cv::THRESH_BINARY);
    // Remove what is already explained: the face with its neck, the tracked hand and its arm.
    const cv::Point origin = out.cells.tl();
    auto toCell = [&](cv::Point2f p) {
        return cv::Point(static_cast<int>(p.x / sx), static_cast<int>(p.y / sy)) - origin;
    };
    cv::ellipse(mask, toCell(face.pos),
                cv::Size(static_cast<int>(tuning.acquireFaceMaskWidthFaceR * face.r / sx),
                         static_cast<int>(tuning.acquireFaceMaskHeightFaceR * face.r / sy)),
                face.roll * -1.0, 0, 360, 0, cv::FILLED);
    cv::rectangle(mask, toCell(face.pos + cv::Point2f(-tuning.acquireNeckHalfWidthFaceR * face.r, 0)),
                  toCell(face.pos +
                         cv::Point2f(tuning.acquireNeckHalfWidthFaceR * face.r, tuning.acquireNeckDepthFaceR * face.r)),
                  0, cv::FILLED);
    for (std::size_t g = 0; g < hands.size(); ++g) {
        const HandTrack& h = hands[g];
        if (!h.active || static_cast<int>(g) == keepHand) continue;
        cv::circle(mask, toCell(h.pos), static_cast<int>(tuning.acquireHandMaskR1 * h.r / sx) + 1, 0, cv::FILLED);
        for (const SupportRing& ring : h.rings)
            cv::circle(mask, toCell({ring.x, ring.y}),
                       static_cast<int>(tuning.acquireRingMaskR2 * ring.radius / sx) + 1, 0, cv::FILLED);
        if (!h.rings.empty()) {
            // The forearm goes on past the last ring to the elbow: not a new hand either.
            const SupportRing& last = h.rings.back();
            const cv::Point2f dir = unit(cv::Point2f{last.x, last.y} - h.pos);
            const cv::Point2f end = cv::Point2f{last.x, last.y} + dir * (tuning.acquireForearmLengthR2 * last.radius);
            cv::line(mask, toCell({last.x, last.y}), toCell(end), 0,
                     std::max(1, static_cast<int>(tuning.acquireForearmThicknessR2 * last.radius / sx)));
        }
    }
    // Bare upper arms are skin of no hand.
    for (const UpperArm& arm : upperArms)
        if (arm.bare)
            cv::line(mask, toCell(arm.shoulder), toCell(arm.elbow), 0,
                     std::max(1, static_cast<int>(2.0f * arm.radius / sx)));
    // Skin that never moves is the room's (a wall, a shelf), not a hand.
    mask.setTo(0, statics.staticMask(grid, out.cells));
    openSquare(mask, mask, 3);
    return out;
}

std::optional<cv::Point2f> palmAtArmEnd(const UnexplainedSkin& skin, cv::Point2f handPos, float handRadius,
                                        cv::Point2f elbow, float maxBlobDisks, const FaceTrack& face,
                                        const TrackerTuning& tuning) {
    const float sx = skin.sx, sy = skin.sy;
    if (skin.mask.empty()) return std::nullopt;
    // Cells of `skin.mask` and frame pixels.
    auto toCell = [&](cv::Point2f p) {
        return cv::Point2f(p.x / sx - 0.5f - static_cast<float>(skin.cells.x),
                           p.y / sy - 0.5f - static_cast<float>(skin.cells.y));
    };
    auto toPx = [&](cv::Point2f c) {
        return cv::Point2f((c.x + 0.5f + static_cast<float>(skin.cells.x)) * sx,
                           (c.y + 0.5f + static_cast<float>(skin.cells.y)) * sy);
    };
    // The blob under the hand: of the blobs its disk touches, the one that holds most of the disk.
    const cv::Point2f hc = toCell(handPos);
    const float rc = std::max(1.0f, handRadius / sx);
    const int x0 = std::max(0, static_cast<int>(hc.x - rc)),
              x1 = std::min(skin.mask.cols - 1, static_cast<int>(hc.x + rc));
    const int y0 = std::max(0, static_cast<int>(hc.y - rc)),
              y1 = std::min(skin.mask.rows - 1, static_cast<int>(hc.y + rc));
    auto inDisk = [&](int x, int y) {
        const float dx = static_cast<float>(x) - hc.x, dy = static_cast<float>(y) - hc.y;
        return dx * dx + dy * dy <= rc * rc;
    };
    cv::Mat filled = skin.mask.clone();
    struct Fill {
        int area = 0, inDisk = 0;
        cv::Rect box;
    };
    std::vector<Fill> fills;  // fills[i] painted i + 1 (skin is 255)
    constexpr int kMaxFills = 254;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            if (!inDisk(x, y)) continue;
            std::uint8_t& v = filled.at<std::uint8_t>(y, x);
            if (v == 255 && static_cast<int>(fills.size()) < kMaxFills) {
                Fill f;
                f.area = cv::floodFill(filled, {x, y}, static_cast<int>(fills.size()) + 1, &f.box, 0, 0, 8);
                fills.push_back(f);
            }
            if (v > 0 && v < 255) ++fills[static_cast<std::size_t>(v - 1)].inDisk;
        }
    const auto most =
        std::max_element(fills.begin(), fills.end(), [](const Fill& a, const Fill& b) { return a.inDisk < b.inDisk; });
    if (most == fills.end()) return std::nullopt;
    const int label = static_cast<int>(most - fills.begin()) + 1, area = most->area;
    const cv::Rect bb = most->box;
    const float diskCells = static_cast<float>(CV_PI) * handRadius * handRadius / (sx * sy);
    if (static_cast<float>(area) > maxBlobDisks * diskCells) return std::nullopt;
    // A blob cut by the part's edge (not the frame's) runs on beyond a forearm's reach: not one arm.
    const cv::Rect& part = skin.cells;
    const bool cutLeft = bb.x == 0 && part.x > 0, cutTop = bb.y == 0 && part.y > 0;
    const bool cutRight = bb.br().x == part.width && part.br().x < skin.gridSize.width;
    const bool cutBottom = bb.br().y == part.height && part.br().y < skin.gridSize.height;
    if (cutLeft || cutTop || cutRight || cutBottom) return std::nullopt;
    const cv::Mat blob = filled(bb) == label;
    const cv::Point2f offset(static_cast<float>(bb.x), static_cast<float>(bb.y));
    const std::vector<BlobFarEnd> ends = farEndsAlongBlob(blob, {toCell(elbow) - offset});
    if (ends.empty() || !ends[0].valid) return std::nullopt;
    const BlobFarEnd& e = ends[0];
    if (dist(toPx(cv::Point2f(e.start) + offset), elbow) > tuning.armFromElbowFaceR * face.r) return std::nullopt;
    const cv::Point2f end = toPx(cv::Point2f(e.end) + offset);
    const cv::Point2f back = toPx(pointBackAlongPath(e.path, tuning.armHandBackR1 * handRadius / sx) + offset);
    return end + unit(back - end) * std::min(handRadius, e.length * sx);
}

std::vector<HandCandidate> findHandCandidates(const cv::Mat& img, const FaceTrack& face, const HandPair& hands,
                                              const SkinModel& skin, int skinThreshold, bool mirrored, float handRadius,
                                              const std::array<UpperArm, 2>& upperArms, const StaticBackground& statics,
                                              const TrackerTuning& tuning) {
    const float rGuess = handRadius;
    const UnexplainedSkin unexplained =
        unexplainedSkin(img, face, hands, skin, skinThreshold, rGuess, upperArms, statics, tuning);
    const cv::Mat& mask = unexplained.mask;
    const float sx = unexplained.sx, sy = unexplained.sy;
    cv::Mat labels, stats, cents;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8, CV_32S);
    const float diskCells = static_cast<float>(CV_PI) * rGuess * rGuess / (sx * sy);  // a hand's disk
    const float minArea = tuning.minHandBlobDisks * diskCells, maxArmArea = tuning.maxArmBlobDisks * diskCells;
    // The lap, which hands rest near: a blob's hand end, and the order of the candidates.
    const cv::Point2f lap = face.pos + cv::Point2f(0, tuning.lapBelowFaceR * face.r);
    std::vector<HandCandidate> cands;
    for (int k = 1; k < n; ++k) {
        const float area = static_cast<float>(stats.at<int>(k, cv::CC_STAT_AREA));
        if (area < minArea) continue;
        const cv::Point2f cen((static_cast<float>(cents.at<double>(k, 0)) + 0.5f) * sx,
                              (static_cast<float>(cents.at<double>(k, 1)) + 0.5f) * sy);
        const cv::Rect bb(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                          stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
        // A forearm that starts at the elbow of a bare upper arm: its hand is the end farthest from
        // that elbow along the blob. Two forearms merged in one blob are split where they meet.
        if (upperArms[0].bare || upperArms[1].bare) {
            const cv::Mat blob = labels(bb) == k;
            std::vector<cv::Point2f> elbows;
            std::vector<int> owners;
            for (int h = 0; h < 2; ++h) {
                const UpperArm& arm = upperArms[static_cast<std::size_t>(h)];
                if (!arm.bare) continue;
                elbows.push_back({arm.elbow.x / sx - 0.5f - static_cast<float>(bb.x),
                                  arm.elbow.y / sy - 0.5f - static_cast<float>(bb.y)});
                owners.push_back(h);
            }
            const std::vector<BlobFarEnd> ends = farEndsAlongBlob(blob, elbows);
            auto toPx = [&](cv::Point2f c) {
                return cv::Point2f((c.x + 0.5f + static_cast<float>(bb.x)) * sx,
                                   (c.y + 0.5f + static_cast<float>(bb.y)) * sy);
            };
            bool anchored = false;
            for (std::size_t s = 0; s < ends.size(); ++s) {
                const BlobFarEnd& e = ends[s];
                if (!e.valid || dist(toPx(cv::Point2f(e.start)), toPx(elbows[s])) > tuning.armFromElbowFaceR * face.r)
                    continue;
                anchored = true;
                const cv::Point2f end = toPx(cv::Point2f(e.end));
                // An arm that ends at the frame's side or top goes on beyond it: no hand of this
                // blob (TRACKER.md addition 40). On the real tuning set (hagrid_call_1f5fb137) the
                // bare elbow, cut by the frame's left edge 48 px from the elbow, was taken as the
                // right hand while the hand was at the chin.
                if (endsAtSideOrTop(end, img.size(), tuning.armEndEdgeMarginR1 * rGuess)) continue;
                const float lenPx = e.length * sx;
                const cv::Point2f back = toPx(pointBackAlongPath(e.path, tuning.armHandBackR1 * rGuess / sx));
                const cv::Point2f inward = unit(back - end);
                const cv::Point2f palm = end + inward * std::min(rGuess, lenPx);
                const cv::Point2f towards = toPx(pointBackAlongPath(e.path, tuning.armTowardsR1 * rGuess / sx));
                cands.push_back({palm, dist(towards, palm) > rGuess ? towards : palm + inward * rGuess, area,
                                 palm.x - face.pos.x, owners[s], lenPx, palm, area > maxArmArea});
            }
            if (anchored) continue;
        }
        // The blob is forearm + hand (the sleeve ends it at the elbow). Of its two ends along
        // the principal axis, the hand is the one nearer the body's working area in front of
        // the chest: elbows hang outwards, hands hold the wheel or rest near the lap. A raised
        // forearm's hand is its upper end instead, and the forearm takes its place in the order
        // by its elbow end (the hand is far from the lap, the elbow is not).
        double sxx = 0, syy = 0, sxy = 0;
        for (int y = bb.y; y < bb.y + bb.height; ++y)
            for (int x = bb.x; x < bb.x + bb.width; ++x) {
                if (labels.at<int>(y, x) != k) continue;
                const double dx = (x + 0.5) * sx - cen.x, dy = (y + 0.5) * sy - cen.y;
                sxx += dx * dx;
                syy += dy * dy;
                sxy += dx * dy;
            }
        const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
        const cv::Point2f axis(static_cast<float>(std::cos(theta)), static_cast<float>(std::sin(theta)));
        float pMin = 0, pMax = 0;
        cv::Point2f eMin = cen, eMax = cen;
        for (int y = bb.y; y < bb.y + bb.height; ++y)
            for (int x = bb.x; x < bb.x + bb.width; ++x) {
                if (labels.at<int>(y, x) != k) continue;
                const cv::Point2f p = cellCentre(x, y, sx, sy);
                const float proj = (p - cen).dot(axis);
                if (proj < pMin) {
                    pMin = proj;
                    eMin = p;
                }
                if (proj > pMax) {
                    pMax = proj;
                    eMax = p;
                }
            }
        const cv::Point2f upper = eMin.y < eMax.y ? eMin : eMax, lower = eMin.y < eMax.y ? eMax : eMin;
        const float edgeMargin = 2.0f * std::max(sx, sy);
        const bool raised = isRaisedForearm(upper, lower, face, rGuess, img.size(), edgeMargin, tuning);
        bool hanging = false;
        if (!raised && area <= maxArmArea)
            for (const UpperArm& arm : upperArms)
                hanging = hanging || (arm.seen && isHangingArm(upper, lower, arm.elbow, face, rGuess, img.size(),
                                                               edgeMargin, tuning));
        cv::Point2f far = raised ? upper : (hanging ? lower : (dist(eMin, lap) < dist(eMax, lap) ? eMin : eMax));
        // The hand below a hanging arm may be a blob of its own: seen on hagrid_rock_18e20af8, a watch
        // band and the opened mask cut the hand off the wrist 23 px (two R1) below the arm's end.
        if (hanging)
            if (const auto beyond = handBeyondArmEnd(labels, stats, k, lower, unit(lower - upper),
                                                     tuning.hangingHandGapR1 * rGuess, minArea, maxArmArea, sx, sy))
                far = *beyond;
        cv::Point2f inwardTo = cen;
        // Larger than any arm: the room's, perhaps with a hand touching it where it comes nearest
        // the lap (skin-none-s4, skin-s2: the ends along its axis lay in the room, far from the hand).
        if (!raised && area > maxArmArea)
            std::tie(far, inwardTo) = nearestCellAndZone(labels, k, bb, sx, sy, lap, tuning.bigBlobHandZoneR1 * rGuess);
        const cv::Point2f inward = unit(inwardTo - far);
        const float blobLen = dist(far, cen);
        const cv::Point2f palm = far + inward * std::min(rGuess, blobLen);
        // The forearm direction: along the blob when a forearm is seen beyond the palm;
        // otherwise (a sleeve over it) the anatomical default, down and out to the side.
        const int side = cen.x < face.pos.x ? (mirrored ? 1 : 0) : (mirrored ? 0 : 1);
        const cv::Point2f towards =
            blobLen > tuning.forearmSeenR1 * rGuess
                ? cen + inward * rGuess
                : palm + unit(cv::Point2f(tuning.defaultForearmSideways * imageSideSign(side, mirrored), 1.0f)) *
                             (tuning.defaultForearmReachR1 * rGuess);
        cands.push_back({palm, towards, area, cen.x - face.pos.x, -1, 0.0f, raised ? lower : palm, area > maxArmArea});
    }
    // Out of the person's reach: the room's.
    std::erase_if(cands, [&](const HandCandidate& c) { return dist(c.palm, face.pos) > tuning.maxHandReachFaceR * face.r; });
    // Nearest the body first: a skin-coloured patch of the room may be larger than any arm, but
    // the person's hands are in front of the chest (the working area below the face).
    std::sort(cands.begin(), cands.end(), [&](const HandCandidate& a, const HandCandidate& b) {
        return dist(a.bodyEnd, lap) < dist(b.bodyEnd, lap);
    });
    return cands;
}

}  // namespace hd
