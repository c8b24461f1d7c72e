#include "tracker/BodyAnchors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "tracker/ChainModel.h"
#include "tracker/PointMath.h"

namespace hd {

cv::Point2f shoulderOf(const FaceTrack& face, int hand, bool mirrored, const TrackerTuning& tuning) {
    return face.pos + cv::Point2f(imageSideSign(hand, mirrored) * tuning.shoulderSidewaysFaceR * face.r,
                                  tuning.shoulderBelowFaceR * face.r);
}

bool onFaceOrNeck(cv::Point2f p, const FaceTrack& face, float stopFaceR, float neckHalfWidthFaceR,
                  float neckDepthFaceR) {
    return face.active && (dist(p, face.pos) < stopFaceR * face.r ||
                           (std::abs(p.x - face.pos.x) < neckHalfWidthFaceR * face.r && p.y > face.pos.y &&
                            p.y < face.pos.y + neckDepthFaceR * face.r));
}

bool endsAtSideOrTop(cv::Point2f end, cv::Size frame, float margin) {
    return end.x < margin || end.y < margin || end.x >= static_cast<float>(frame.width) - margin;
}

namespace {

// The box, frame pixels, outside which a point is clear of hand `h` (its disk of
// upperArmHandClearR1 and its rings' of upperArmRingClearR2), with a pixel to spare: the samples of
// findUpperArm outside it skip the distances to the hand and each of its rings.
cv::Rect2f handClearBox(const HandTrack& h, const TrackerTuning& tuning) {
    float x0 = h.pos.x - tuning.upperArmHandClearR1 * h.r, x1 = h.pos.x + tuning.upperArmHandClearR1 * h.r;
    float y0 = h.pos.y - tuning.upperArmHandClearR1 * h.r, y1 = h.pos.y + tuning.upperArmHandClearR1 * h.r;
    for (const SupportRing& ring : h.rings) {
        const float reach = tuning.upperArmRingClearR2 * ring.radius;
        x0 = std::min(x0, ring.x - reach);
        x1 = std::max(x1, ring.x + reach);
        y0 = std::min(y0, ring.y - reach);
        y1 = std::max(y1, ring.y + reach);
    }
    return {x0 - 1.0f, y0 - 1.0f, x1 - x0 + 2.0f, y1 - y0 + 2.0f};
}

}  // namespace

UpperArm findUpperArm(const cv::Mat& img, const FaceTrack& face, int hand, bool mirrored, const HandPair& hands,
                      const SkinModel& skin, int skinThreshold, const TrackerTuning& tuning) {
    UpperArm arm;
    arm.shoulder = shoulderOf(face, hand, mirrored, tuning);
    arm.radius = tuning.upperArmRadiusFaceR * face.r;
    const float len = tuning.upperArmFaceR * face.r;
    const float out = imageSideSign(hand, mirrored);
    const cv::Point2f hang = unit(cv::Point2f(out * tuning.upperArmOutward, 1.0f));
    arm.elbow = arm.shoulder + hang * len;
    // Samples along the arm's middle (its top may be under a short sleeve, its bottom behind the
    // hand), three across, for each angle tried.
    constexpr int kAlong = 4, kAcross = 3;
    const int angles = 2 * static_cast<int>(tuning.upperArmSwingDeg / tuning.upperArmStepDeg) + 1;
    cv::Mat samples(angles, kAlong * kAcross, CV_8UC3, cv::Scalar(0, 0, 0));
    cv::Mat usable(angles, kAlong * kAcross, CV_8UC1, cv::Scalar(0));
    std::vector<cv::Point2f> dirs;
    const std::array<cv::Rect2f, 2> clearOf{handClearBox(hands[0], tuning), handClearBox(hands[1], tuning)};
    // Where a hand or its (bare) forearm may lie in front of the arm or the chest beside it.
    const auto byHand = [&](cv::Point2f p) {
        for (std::size_t g = 0; g < hands.size(); ++g) {
            const HandTrack& h = hands[g];
            if (h.active && clearOf[g].contains(p) &&
                (dist(p, h.pos) < tuning.upperArmHandClearR1 * h.r ||
                 nearRings(p, h.rings, 0.0f, tuning.upperArmRingClearR2)))
                return true;
        }
        return false;
    };
    for (int a = 0; a < angles; ++a) {
        const float deg = -tuning.upperArmSwingDeg + tuning.upperArmStepDeg * static_cast<float>(a);
        const float rad = deg * static_cast<float>(CV_PI) / 180.0f;
        const cv::Point2f d(hang.x * std::cos(rad) - hang.y * std::sin(rad), hang.x * std::sin(rad) + hang.y * std::cos(rad));
        dirs.push_back(d);
        const cv::Point2f n(-d.y, d.x);
        for (int i = 0; i < kAlong; ++i)
            for (int j = 0; j < kAcross; ++j) {
                const float along = tuning.upperArmSampleFrom +
                                    (tuning.upperArmSampleTo - tuning.upperArmSampleFrom) * static_cast<float>(i) /
                                        static_cast<float>(kAlong - 1);
                const cv::Point2f p =
                    arm.shoulder + d * (along * len) + n * (0.5f * arm.radius * static_cast<float>(j - 1));
                const int x = cvRound(p.x), y = cvRound(p.y);
                if (x < 0 || y < 0 || x >= img.cols || y >= img.rows || byHand(p)) continue;
                samples.at<cv::Vec3b>(a, i * kAcross + j) = img.at<cv::Vec3b>(y, x);
                usable.at<std::uint8_t>(a, i * kAcross + j) = 1;
            }
    }
    cv::Mat ycc;
    cv::cvtColor(samples, ycc, cv::COLOR_BGR2YCrCb);
    float bestShare = -1.0f;
    // The middle angle (straight down and out) first, then outwards from it: ties keep the nearer.
    const int mid = angles / 2;
    for (int o = 0; o < angles; ++o) {
        const int a = mid + (o % 2 == 1 ? (o + 1) / 2 : -(o / 2));
        int seen = 0, skinCount = 0;
        for (int k = 0; k < kAlong * kAcross; ++k) {
            if (!usable.at<std::uint8_t>(a, k)) continue;
            ++seen;
            const cv::Vec3b c = ycc.at<cv::Vec3b>(a, k);
            skinCount += skin.probability(c[0], c[1], c[2]) > skinThreshold;
        }
        if (seen < kAlong * kAcross / 3) continue;
        const float share = static_cast<float>(skinCount) / static_cast<float>(seen);
        if (share > bestShare) {
            bestShare = share;
            arm.elbow = arm.shoulder + dirs[static_cast<std::size_t>(a)] * len;
        }
    }
    // Clothing that reads as skin (a red top) is no bare arm: the chest beside it must not be skin.
    // A bare forearm held across the chest (a hand raised to the face) is skin there too, and
    // counted, the arm beside it read as clothed and its skin went to the hand: on the tuning set
    // sleeve-none-s3 (`hands_over_face`, 640x480) the right hand's estimate then stayed on its
    // upper arm at the shoulder for the rest of the clip (TRACKER.md addition 38).
    int chestSeen = 0, chestSkin = 0;
    for (int k = 0; k < 4; ++k) {
        const cv::Point2f p = face.pos + cv::Point2f(out * tuning.chestSidewaysFaceR * face.r,
                                                     (tuning.chestBelowFaceR + 0.25f * static_cast<float>(k - 1)) * face.r) +
                              cv::Point2f(out * 0.25f * static_cast<float>(k % 2) * face.r, 0.0f);
        const int x = cvRound(p.x), y = cvRound(p.y);
        if (x < 0 || y < 0 || x >= img.cols || y >= img.rows || byHand(p)) continue;
        ++chestSeen;
        chestSkin += skin.isSkin(img, {x, y}, skinThreshold);
    }
    const bool chestIsClothing = chestSeen > 0 && chestSkin * 2 < chestSeen;
    arm.seen = bestShare >= 0.0f && chestSeen > 0;
    arm.bare = chestIsClothing && bestShare >= tuning.bareUpperArmShare;
    return arm;
}

std::optional<cv::Point2f> straightForearmHand(const cv::Mat& img, const SkinModel& skin, int skinThreshold,
                                               cv::Point2f elbow, cv::Point2f shoulder, float handRadius,
                                               const FaceTrack& face, const HandTrack& other,
                                               const TrackerTuning& tuning) {
    if (!(handRadius > 0.0f) || !(face.r > 0.0f) || img.empty()) return std::nullopt;
    const float step = tuning.forearmRayStepR1 * handRadius;
    const float across = tuning.forearmRayAcrossR1 * handRadius;
    const int steps = static_cast<int>(std::ceil(tuning.maxForearmFromElbowFaceR * face.r / step));
    const cv::Point2f up = unit(shoulder - elbow);
    std::vector<cv::Point2f> dirs;
    const int turns = cvRound(360.0f / tuning.forearmRayStepDeg);
    for (int i = 0; i < turns; ++i) {
        const float rad = tuning.forearmRayStepDeg * static_cast<float>(i) * static_cast<float>(CV_PI) / 180.0f;
        const cv::Point2f d(std::cos(rad), std::sin(rad));
        if (d.dot(up) <= tuning.forearmRayShoulderConeCos) dirs.push_back(d);
    }
    const float otherStop = tuning.forearmRayOtherHandStopR1 * other.r,
                edgeMargin = tuning.armEndEdgeMarginR1 * handRadius;
    const auto spoils = [&](cv::Point2f q) {
        if (q.x < 0 || q.y < 0 || q.x >= static_cast<float>(img.cols) || q.y >= static_cast<float>(img.rows)) return true;
        if (onFaceOrNeck(q, face, tuning.forearmRayFaceStopFaceR, tuning.forearmRayNeckHalfWidthFaceR,
                         tuning.forearmRayNeckDepthFaceR))
            return true;
        return other.active && dist(q, other.pos) < otherStop;
    };
    const auto skinAt = [&](cv::Point2f p) { return skin.isSkin(img, {cvRound(p.x), cvRound(p.y)}, skinThreshold); };
    int bestRun = -1;
    bool bestUnspoilt = false;
    cv::Point2f bestDir;
    for (const cv::Point2f d : dirs) {
        const cv::Point2f n(-d.y, d.x);
        int run = 0, gap = 0;  // the run's last sample; misses since it
        bool unspoilt = true, ranOn = true;
        for (int k = 1; k <= steps; ++k) {
            const cv::Point2f q = elbow + d * (step * static_cast<float>(k));
            if (spoils(q)) {
                unspoilt = false;
                break;
            }
            // Two of the three across: the third is looked at only when the first two disagree.
            const bool centre = skinAt(q), left = skinAt(q - n * across);
            if (centre == left ? centre : skinAt(q + n * across)) {
                run = k;
                gap = 0;
            } else if (++gap > (run == 0 ? tuning.forearmRayStartGapSamples : tuning.forearmRayGapSamples)) {
                ranOn = false;
                break;
            }
        }
        // Skin out to a forearm's reach: the arm runs into the room, no end. Nor where the run ends
        // at the frame's side or top, which may cut it (the room's skin-coloured things beside the
        // person, seen on skin-none-s4); at the bottom a lowered hand is cut by the frame.
        if (ranOn) unspoilt = false;
        if (run > 0 && endsAtSideOrTop(elbow + d * (step * static_cast<float>(run)), img.size(), edgeMargin))
            unspoilt = false;
        if (run > bestRun) {
            bestRun = run;
            bestUnspoilt = unspoilt;
            bestDir = d;
        }
    }
    const float length = step * static_cast<float>(bestRun);
    if (!bestUnspoilt || length < tuning.forearmRayMinFaceR * face.r) return std::nullopt;
    return elbow + bestDir * std::max(0.0f, length - tuning.forearmRayHandBackR1 * handRadius);
}

std::vector<BlobFarEnd> farEndsAlongBlob(const cv::Mat& blob, const std::vector<cv::Point2f>& sources) {
    CV_Assert(blob.type() == CV_8UC1);
    std::vector<BlobFarEnd> ends(sources.size());
    const int w = blob.cols, h = blob.rows;
    // The blob cell nearest each source (straight-line distance: the source may lie off the blob).
    for (std::size_t s = 0; s < sources.size(); ++s) {
        float best = std::numeric_limits<float>::max();
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* row = blob.ptr<std::uint8_t>(y);
            for (int x = 0; x < w; ++x) {
                if (!row[x]) continue;
                const float d = length(static_cast<float>(x) - sources[s].x, static_cast<float>(y) - sources[s].y);
                if (d < best) {
                    best = d;
                    ends[s].start = {x, y};
                    ends[s].valid = true;
                }
            }
        }
    }
    // Dijkstra from all sources at once: each cell keeps its distance, its source and its parent.
    const float inf = std::numeric_limits<float>::max();
    std::vector<float> distance(static_cast<std::size_t>(w * h), inf);
    std::vector<int> owner(static_cast<std::size_t>(w * h), -1), parent(static_cast<std::size_t>(w * h), -1);
    using Item = std::tuple<float, int>;  // distance, cell index
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (std::size_t s = 0; s < sources.size(); ++s) {
        if (!ends[s].valid) continue;
        const int i = ends[s].start.y * w + ends[s].start.x;
        if (distance[static_cast<std::size_t>(i)] == 0.0f) continue;  // two sources share a start
        distance[static_cast<std::size_t>(i)] = 0.0f;
        owner[static_cast<std::size_t>(i)] = static_cast<int>(s);
        open.emplace(0.0f, i);
    }
    const float diag = std::sqrt(2.0f);
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d > distance[static_cast<std::size_t>(i)]) continue;
        const int x = i % w, y = i / w;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h || !blob.at<std::uint8_t>(ny, nx)) continue;
                const int j = ny * w + nx;
                const float nd = d + (dx != 0 && dy != 0 ? diag : 1.0f);
                if (nd < distance[static_cast<std::size_t>(j)]) {
                    distance[static_cast<std::size_t>(j)] = nd;
                    owner[static_cast<std::size_t>(j)] = owner[static_cast<std::size_t>(i)];
                    parent[static_cast<std::size_t>(j)] = i;
                    open.emplace(nd, j);
                }
            }
    }
    std::vector<int> farCell(sources.size(), -1);
    for (int i = 0; i < w * h; ++i) {
        const int s = owner[static_cast<std::size_t>(i)];
        if (s < 0) continue;
        BlobFarEnd& e = ends[static_cast<std::size_t>(s)];
        if (farCell[static_cast<std::size_t>(s)] < 0 || distance[static_cast<std::size_t>(i)] > e.length) {
            e.length = distance[static_cast<std::size_t>(i)];
            farCell[static_cast<std::size_t>(s)] = i;
        }
    }
    for (std::size_t s = 0; s < sources.size(); ++s) {
        BlobFarEnd& e = ends[s];
        if (!e.valid) continue;
        if (farCell[s] < 0) {
            // Shares its start with an earlier source, which took the part: the start alone.
            e.end = e.start;
            e.path = {e.start};
            continue;
        }
        for (int i = farCell[s]; i >= 0; i = parent[static_cast<std::size_t>(i)]) e.path.emplace_back(i % w, i / w);
        e.end = e.path.front();
    }
    return ends;
}

cv::Point2f pointBackAlongPath(const std::vector<cv::Point>& path, float back) {
    CV_Assert(!path.empty());
    float along = 0.0f;
    for (std::size_t k = 1; k < path.size(); ++k) {
        along += length(static_cast<float>(path[k].x - path[k - 1].x), static_cast<float>(path[k].y - path[k - 1].y));
        if (along >= back) return cv::Point2f(path[k]);
    }
    return cv::Point2f(path.back());
}

}  // namespace hd
