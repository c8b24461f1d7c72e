#include "tracker/Tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracker/Centroid.h"
#include "tracker/ChainModel.h"
#include "tracker/FaceDetector.h"
#include "tracker/GridMorphology.h"
#include "tracker/GridResample.h"
#include "tracker/SkinModel.h"

namespace hd {

namespace {

// =============================================================================================
// Search windows on a bounded sampling grid
// =============================================================================================
// Every per-frame measurement reads a square window around a part's predicted centre, resampled
// (INTER_LINEAR on the ROI only) to a grid of at most gridSize x gridSize cells. The work per
// frame therefore depends on the grid, not on the frame resolution: a 1280x720 frame costs what a
// 320x240 one does once the parts are found.

struct Window {
    cv::Rect roi;            ///< frame pixels covered
    float cellX = 1, cellY = 1;  ///< frame pixels per cell
    cv::Mat ycc;             ///< YCrCb cells
    cv::Mat skin;            ///< 8UC1, 255 = skin cell
    cv::Mat edge;            ///< 8UC1, 255 = edge cell (skin contour or luminance edge near skin)
    cv::Mat core;            ///< 8UC1: the skin cells the centroids use (the palm for hands: fingers opened away)
    cv::Mat bgrCells, skinBuf, edgeBuf, coreBuf;  ///< reused buffers
    bool valid() const { return !skin.empty(); }
    float fx(int i) const { return static_cast<float>(roi.x) + (static_cast<float>(i) + 0.5f) * cellX - 0.5f; }
    float fy(int j) const { return static_cast<float>(roi.y) + (static_cast<float>(j) + 0.5f) * cellY - 0.5f; }
};

enum class Edges : std::uint8_t {
    None,
    Contour,         ///< the skin region's contour only
    ContourAndLuma,  ///< plus strong luminance edges next to skin (a hand lying on other skin)
};

// Fills `w` (its buffers are reused from call to call: no allocation in steady state).
void sampleWindow(Window& w, const cv::Mat& bgr, const SkinModel& skin, cv::Point2f centre, float half, int grid,
                  int skinThreshold, Edges edges, bool palmCore = false) {
    w.skin.release();
    w.edge.release();
    w.core.release();
    half = std::max(half, 2.0f);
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
    openSquare(w.skin, w.skin, 3);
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
            dilateRect(w.skin, dil, 3, 3);
            cv::Mat strong = (mag > 40) & dil;
            cv::bitwise_or(w.edge, strong, w.edge);
        }
    }
}

// A part competing for cells (power-diagram assignment, see ownsCell): a disk (a == b) or a
// capsule (a forearm segment between two consecutive support rings).
struct Competitor {
    cv::Point2f p;   ///< centre, or one end of the segment
    float r;
    cv::Point2f b{std::nanf(""), 0.0f};  ///< other end of the segment; NaN for a disk
    bool capsule() const { return !std::isnan(b.x); }
    float dist2(cv::Point2f q) const {
        cv::Point2f c = p;
        if (capsule()) {
            const cv::Point2f ab = b - p;
            const float l2 = ab.dot(ab);
            const float t = l2 > 0 ? std::clamp((q - p).dot(ab) / l2, 0.0f, 1.0f) : 0.0f;
            c = p + ab * t;
        }
        const float dx = q.x - c.x, dy = q.y - c.y;
        return dx * dx + dy * dy;
    }
};

struct Measurement {
    bool valid = false;
    cv::Point2f p;          ///< Eq. 3 centre
    float area = 0;         ///< own skin area, frame px^2
    float fill = 0;         ///< fraction of the disk of radius R that is skin (any owner)
    float ownFill = 0;      ///< fraction of the disk of radius R that is own skin
    cv::Mat ownMask;        ///< own skin cells within maxD (for the shape descriptor)
    cv::Mat coreMask;       ///< own palm cells (fingers opened away)
    float palmRadiusCells = 0;  ///< radius of the largest disk inside the palm cells (grid cells)
    cv::Point2f palmCentre;     ///< its centre, frame px (valid when palmRadiusCells > 0)
    double mu20 = 0, mu02 = 0, mu11 = 0;  ///< second central moments of own skin, frame px^2
};

// How far out (in R1) a hand's shape mask reaches: finger tips are about two palm radii out.
constexpr float kShapeReach = 2.1f;

// Mean-shift-like iterations of Eq. 1-3 restricted to the part's disk and its power-diagram cell.
// The competitors do not move during the iterations, so each cell's best competitor distance is
// computed once (for skin and edge cells near the start only), and competitors that cannot win
// any cell of the window are dropped first.
Measurement measurePart(const Window& w, cv::Point2f start, float r, float maxD, const std::vector<Competitor>& others,
                        float wc, float we, int iterations, bool wantMask, float palmWeight = 0.0f) {
    Measurement m;
    if (!w.valid() || !(r > 0.5f)) return m;
    // The centre moves less than r/2 over the iterations; the shape mask looks further out, to the
    // finger tips.
    const float reach = std::max(maxD + 0.5f, wantMask ? kShapeReach + 0.5f : 0.0f) * r;
    const cv::Rect2f box(start.x - reach, start.y - reach, 2 * reach, 2 * reach);
    std::vector<Competitor> near;
    for (const Competitor& c : others) {
        // Nearest point of the competitor to the box, against the box's farthest reach of self.
        const cv::Point2f q(std::clamp(c.p.x, box.x, box.x + box.width), std::clamp(c.p.y, box.y, box.y + box.height));
        float d2 = c.dist2(q);
        if (c.capsule()) {
            const cv::Point2f q2(std::clamp(c.b.x, box.x, box.x + box.width), std::clamp(c.b.y, box.y, box.y + box.height));
            d2 = std::min(d2, c.dist2(q2));
            const cv::Point2f mid = 0.5f * (c.p + c.b);
            const cv::Point2f q3(std::clamp(mid.x, box.x, box.x + box.width), std::clamp(mid.y, box.y, box.y + box.height));
            d2 = std::min(d2, c.dist2(q3));
        }
        if (d2 < (maxD * 2.2f * c.r) * (maxD * 2.2f * c.r)) near.push_back(c);
    }
    // limit2[cell]: squared normalised distance of the nearest competitor (cells out of reach: -1).
    const int cols = w.skin.cols, rows = w.skin.rows;
    thread_local std::vector<float> limit2;
    limit2.assign(static_cast<std::size_t>(cols * rows), -1.0f);
    for (int j = 0; j < rows; ++j) {
        const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
        const std::uint8_t* e = w.edge.empty() ? nullptr : w.edge.ptr<std::uint8_t>(j);
        const float py = w.fy(j);
        if (std::abs(py - start.y) > reach) continue;
        for (int i = 0; i < cols; ++i) {
            if (!sk[i] && !(e && e[i])) continue;
            const cv::Point2f q(w.fx(i), py);
            if (std::abs(q.x - start.x) > reach) continue;
            float best = std::numeric_limits<float>::max();
            for (const Competitor& c : near) best = std::min(best, c.dist2(q) / (c.r * c.r));
            limit2[static_cast<std::size_t>(j * cols + i)] = best;
        }
    }
    cv::Point2f x = start;
    const float cellArea = w.cellX * w.cellY;
    const float r2 = r * r, max2 = maxD * maxD;
    // The masks are gathered on the last pass only. A part that converges early gets one more
    // pass at its converged centre for them (without it a hand held still had no shape mask);
    // that pass changes nothing else of the measurement.
    bool finalPass = false, extraPass = false;
    for (int it = 0; it < iterations; ++it) {
        CentroidAccumulator col, edg;
        double sxx = 0, syy = 0, sxy = 0;
        int diskCells = 0, diskSkin = 0, diskOwn = 0, skinCount = 0;
        const bool last = finalPass || it + 1 == iterations;
        if (last && wantMask) {
            m.ownMask = cv::Mat::zeros(w.skin.size(), CV_8UC1);
            m.coreMask = cv::Mat::zeros(w.skin.size(), CV_8UC1);
        }
        for (int j = 0; j < rows; ++j) {
            const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
            const std::uint8_t* co = w.core.ptr<std::uint8_t>(j);
            const std::uint8_t* e = w.edge.empty() ? nullptr : w.edge.ptr<std::uint8_t>(j);
            const float py = w.fy(j);
            const float dy = py - x.y;
            if (dy * dy > std::max(max2, wantMask ? kShapeReach * kShapeReach : 0.0f) * r2) continue;
            const float* lim = &limit2[static_cast<std::size_t>(j * cols)];
            for (int i = 0; i < cols; ++i) {
                const float px = w.fx(i);
                const float dx = px - x.x;
                const float dd = dx * dx + dy * dy;
                if (dd <= r2) {
                    ++diskCells;
                    if (sk[i]) ++diskSkin;
                }
                if (lim[i] < 0.0f) continue;  // neither skin nor edge, or out of reach
                const float d2 = dd / r2;
                if (lim[i] < d2) continue;
                if (d2 > max2) {
                    if (last && wantMask && sk[i] && d2 <= kShapeReach * kShapeReach) m.ownMask.at<std::uint8_t>(j, i) = 255;
                    continue;
                }
                if (co[i]) {
                    col.add(px, py);
                    if (last && wantMask) m.coreMask.at<std::uint8_t>(j, i) = 255;
                }
                if (sk[i]) {
                    ++skinCount;
                    sxx += dx * dx;
                    syy += dy * dy;
                    sxy += dx * dy;
                    if (d2 <= 1.0f) ++diskOwn;
                    if (last && wantMask) m.ownMask.at<std::uint8_t>(j, i) = 255;
                }
                if (e && e[i]) edg.add(px, py);
            }
        }
        if (finalPass) {
            extraPass = true;
            break;
        }
        const Centroid c = col.result();
        const Centroid ec = edg.result();
        m.fill = diskCells ? static_cast<float>(diskSkin) / static_cast<float>(diskCells) : 0.0f;
        m.ownFill = diskCells ? static_cast<float>(diskOwn) / static_cast<float>(diskCells) : 0.0f;
        // Inside a larger skin region (a hand in front of the face) every cell is skin and the
        // colour centroid only repeats the disk's centre: trust the edges instead.
        const float wcEff = m.fill > 0.92f ? wc * 0.2f : wc;
        const auto blended = blendCentroids(c, ec, wcEff, we);
        if (!blended || c.mass < 3 || skinCount < 3) {
            m.valid = false;
            return m;
        }
        m.valid = true;
        m.area = static_cast<float>(skinCount) * cellArea;
        // Moments about the running centre, shifted to the colour centroid.
        const double n = skinCount;
        const double mx = c.p.x - x.x, my = c.p.y - x.y;
        m.mu20 = sxx / n - mx * mx;
        m.mu02 = syy / n - my * my;
        m.mu11 = sxy / n - mx * my;
        cv::Point2f step = *blended - x;
        // Stay within the precomputed reach.
        const float sl = std::hypot(step.x, step.y);
        if (sl > 0.5f * r) step *= 0.5f * r / sl;
        x += step;
        if (sl < 0.05f * w.cellX) finalPass = true;
    }
    m.p = x;
    if (wantMask && m.valid && palmWeight > 0.0f) {
        // Palm prior (beyond the paper): the centre of the largest disk inside the hand's own palm
        // cells, i.e. the peak of their distance transform. Fingers held together make the hand a
        // paddle whose centroid sits between palm and finger tips; the palm is its widest part.
        cv::Mat dt;
        cv::distanceTransform(m.coreMask, dt, cv::DIST_L2, 3);
        double maxV = 0;
        cv::minMaxLoc(dt, nullptr, &maxV);
        if (maxV >= 1.5) {
            CentroidAccumulator peak;
            for (int j = 0; j < dt.rows; ++j) {
                const float* d = dt.ptr<float>(j);
                for (int i = 0; i < dt.cols; ++i)
                    if (d[i] >= 0.85f * static_cast<float>(maxV)) peak.add(w.fx(i), w.fy(j), d[i]);
            }
            const Centroid pc = peak.result();
            if (pc.valid()) {
                m.palmRadiusCells = static_cast<float>(maxV);
                m.palmCentre = pc.p;
            }
            // The prior moves only a centre that was still moving: at rest the Eq. 3 centre is
            // kept as it converged (the prior's pull then only adds jitter).
            if (pc.valid() && !extraPass) m.p = (x * (wc + we) + pc.p * palmWeight) / (wc + we + palmWeight);
        }
    }
    return m;
}

float dist(cv::Point2f a, cv::Point2f b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Roll from the eye line: the non-skin cells (eyes, brows) of the face's upper half form a
// left and a right cluster; the line through their centroids turns with the head. Its angle is
// far less biased than the blob's axis, which the neck, the ears and the hair line all pull
// towards upright. Cells are split in face coordinates of the previous roll.
std::optional<float> eyeLineRoll(const Window& w, cv::Point2f centre, float r, float rollPrevDeg) {
    if (!w.valid()) return std::nullopt;
    const float t = rollPrevDeg * static_cast<float>(CV_PI) / 180.0f;
    // Image -> face coordinates (u right, v down, upright): rotate by +roll (y down flips the sense).
    const float c = std::cos(t), sn = std::sin(t);
    CentroidAccumulator left, right;
    for (int j = 0; j < w.skin.rows; ++j) {
        const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
        for (int i = 0; i < w.skin.cols; ++i) {
            if (sk[i]) continue;
            const float dx = w.fx(i) - centre.x, dy = w.fy(j) - centre.y;
            const float u = c * dx - sn * dy;
            const float v = sn * dx + c * dy;
            if (v < -0.45f * r || v > 0.02f * r) continue;
            const float au = std::abs(u);
            if (au < 0.12f * r || au > 0.68f * r) continue;
            (u < 0 ? left : right).add(w.fx(i), w.fy(j));
        }
    }
    const Centroid l = left.result(), rr = right.result();
    if (l.mass < 2 || rr.mass < 2) return std::nullopt;
    // Balanced clusters only: a hand or hair covering one eye would tilt the line.
    if (l.mass > 2.5 * rr.mass || rr.mass > 2.5 * l.mass) return std::nullopt;
    const cv::Point2f d = rr.p - l.p;
    if (std::hypot(d.x, d.y) < 0.3f * r) return std::nullopt;
    return static_cast<float>(std::atan2(-d.y, d.x) * 180.0 / CV_PI);
}

cv::Point2f unit(cv::Point2f v, cv::Point2f fallback = {0, 1}) {
    const float n = std::hypot(v.x, v.y);
    return n > 1e-6f ? v / n : fallback;
}

float angleDeg(cv::Point2f v) { return std::atan2(v.y, v.x) * 180.0f / static_cast<float>(CV_PI); }

// Direction u turned back to within maxDeg of the reference direction.
cv::Point2f limitTurn(cv::Point2f u, cv::Point2f ref, float maxDeg) {
    const float turn = angleDiffDeg(angleDeg(u), angleDeg(ref));
    if (std::abs(turn) <= maxDeg) return u;
    const float a = (angleDeg(ref) + std::copysign(maxDeg, turn)) * static_cast<float>(CV_PI) / 180.0f;
    return {std::cos(a), std::sin(a)};
}

// =============================================================================================
// Per-part state
// =============================================================================================

struct HandTrack {
    bool active = false;
    TrackState state = TrackState::Lost;
    cv::Point2f pos, vel;
    float r = 0, rCal = 0;
    int calFrames = 0;
    float conf = 0;
    int missFrames = 0;
    int overlapFrames = 0;    ///< frames in a row this hand has overlapped the other one
    float chainMass = 0;      ///< forearm skin the rings saw this frame (ring areas)
    std::vector<SupportRing> rings;
    cv::Point2f elbow;        ///< far end of the chain when last seen clear of the other hand
    HandShapeClassifier shape;
    ShapeHistogram lastHist{};
    bool histValid = false;
    /// Luma around the hand at the end of the last frame, on a fixed grid, for its motion.
    cv::Rect motionArea;
    cv::Mat motionLuma;
};

struct FaceTrack {
    bool active = false;
    TrackState state = TrackState::Lost;
    cv::Point2f pos, vel;
    float r = 0, rCal = 0;
    float rStart = 0;  ///< radius from the detection that started the track (bounds r)
    int calFrames = 0;
    float roll = 0;
    float conf = 0;
    int missFrames = 0;
};

}  // namespace

// =============================================================================================
// Tracker
// =============================================================================================

struct Tracker::Impl {
    TrackerSettings s;
    FaceDetector detector;
    SkinModel skin;
    FaceTrack face;
    std::array<HandTrack, 2> hands;  // [0] = person's right, [1] = person's left
    std::vector<ShapeEvent> events;
    std::string inputMsg;
    std::int64_t framesSeen = 0;
    std::int64_t lastDetectorFrame = -1000000;
    int mergedFrames = 0;   ///< frames the two hands have overlapped (identity ambiguity)
    int sinceSeparated = 1000;
    cv::Mat bgr;            ///< the converted frame when the input is not 8UC3
    mutable std::array<Window, 3> scratch_;  ///< window buffers: face, hand, forearm
    cv::Size frameSize;

    explicit Impl(const TrackerSettings& st) : s(sanitise(st)), detector(s.faceCascadePath, s.detectorWidth) {
        for (HandTrack& h : hands) h.shape = HandShapeClassifier(s.shapeHysteresisFrames, s.shapeMargin);
    }

    static TrackerSettings sanitise(TrackerSettings st) {
        st.gridSize = std::clamp(st.gridSize, 16, 128);
        st.ringsPerArm = std::clamp(st.ringsPerArm, 0, 8);
        st.detectorRetryFrames = std::max(1, st.detectorRetryFrames);
        st.skinAdaptFrames = std::max(1, st.skinAdaptFrames);
        st.maxOccludedFrames = std::max(1, st.maxOccludedFrames);
        auto finiteOr = [](float v, float d) { return std::isfinite(v) ? v : d; };
        st.handWindowScale = std::clamp(finiteOr(st.handWindowScale, 2.6f), 1.5f, 6.0f);
        st.faceWindowScale = std::clamp(finiteOr(st.faceWindowScale, 1.6f), 1.2f, 4.0f);
        st.colorWeight = std::max(0.0f, finiteOr(st.colorWeight, 0.6f));
        st.edgeWeight = std::max(0.0f, finiteOr(st.edgeWeight, 0.4f));
        st.palmWeight = std::clamp(finiteOr(st.palmWeight, 1.0f), 0.0f, 100.0f);
        st.ringRadiusScale = std::clamp(finiteOr(st.ringRadiusScale, 0.62f), 0.2f, 1.5f);
        st.skinThreshold = std::clamp(finiteOr(st.skinThreshold, 0.12f), 0.01f, 0.99f);
        st.skinAdaptRate = std::clamp(finiteOr(st.skinAdaptRate, 0.02f), 0.0f, 1.0f);
        return st;
    }

    static constexpr int kPureOverlapFrames = 12;
    // handMotion: the luma patch covers kMotionHalf R1 each side of the hand on a fixed grid (the
    // cost does not grow with the frame). Over the other forearm the skin measurement moves the
    // motion-predicted hand by this fraction of its difference only (measured on the synthetic set:
    // 0.05-0.1 keep every identity on the plain background, 0.2 does not; 0.05 is worse cluttered).
    static constexpr int kMotionGrid = 48;
    static constexpr float kMotionHalf = 2.0f;
    static constexpr float kOverArmPull = 0.1f;
    // followArmToItsEnd: how far it looks along the arm, and the run of skin beyond the estimate
    // that means the estimate is not at the hand (finger tips reach about 1.6), both in R1.
    static constexpr float kArmEndSearch = 8.0f;
    static constexpr float kArmEndTrigger = 2.6f;
    int skinThr() const { return static_cast<int>(std::lround(s.skinThreshold * 255.0f)); }
    // Image side of a hand: the person's right hand is on the image's left unless mirrored.
    float sideSign(int hand) const {
        const float sgn = hand == 0 ? -1.0f : 1.0f;
        return s.mirrored ? -sgn : sgn;
    }
    cv::Point2f shoulder(int hand) const {
        return face.pos + cv::Point2f(sideSign(hand) * 2.2f * face.r, 2.8f * face.r);
    }

    void resetAll() {
        skin.resetToPrior();
        face = FaceTrack{};
        for (HandTrack& h : hands) {
            h = HandTrack{};
            h.shape = HandShapeClassifier(s.shapeHysteresisFrames, s.shapeMargin);
        }
        events.clear();
        lastDetectorFrame = -1000000;
        mergedFrames = 0;
        sinceSeparated = 1000;
    }

    // ---------------------------------------------------------------------------------------
    // Input
    // ---------------------------------------------------------------------------------------
    const cv::Mat* prepare(const cv::Mat& frame) {
        inputMsg.clear();
        if (frame.empty()) {
            inputMsg = "tracker: empty frame (expected an 8-bit BGR image)";
            return nullptr;
        }
        if (frame.dims != 2 || frame.cols < 16 || frame.rows < 16) {
            inputMsg = "tracker: frame too small (" + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                       "; expected at least 16x16)";
            return nullptr;
        }
        const int ch = frame.channels();
        if (ch != 1 && ch != 3 && ch != 4) {
            inputMsg = "tracker: frame with " + std::to_string(ch) + " channels (expected 1, 3 or 4)";
            return nullptr;
        }
        try {
            const cv::Mat* src = &frame;
            cv::Mat eight;
            if (frame.depth() != CV_8U) {
                double scale = 1.0;
                if (frame.depth() == CV_16U) scale = 1.0 / 257.0;
                if (frame.depth() == CV_32F || frame.depth() == CV_64F) scale = 255.0;
                frame.convertTo(eight, CV_8U, scale);
                src = &eight;
            }
            if (ch == 3) {
                if (src == &frame) return &frame;
                bgr = eight;
            } else if (ch == 4) {
                cv::cvtColor(*src, bgr, cv::COLOR_BGRA2BGR);
            } else {
                // Grey carries no chroma: skin cannot be found, the parts will be reported Lost.
                cv::cvtColor(*src, bgr, cv::COLOR_GRAY2BGR);
                inputMsg = "tracker: grey frame (no colour: skin cannot be detected)";
            }
            return &bgr;
        } catch (const cv::Exception& e) {
            inputMsg = std::string("tracker: cannot convert frame: ") + e.what();
            return nullptr;
        }
    }

    // ---------------------------------------------------------------------------------------
    // Face: acquisition and tracking
    // ---------------------------------------------------------------------------------------
    void startFace(cv::Point2f c, float r) {
        face = FaceTrack{};
        face.active = true;
        face.state = TrackState::Tracking;
        face.pos = c;
        face.r = r;
        face.rStart = r;
        face.rCal = 0;
        face.conf = 0.5f;
    }

    // The background behind the person, sampled on a reduced frame, and weighed out of the skin
    // model (a background/foreground ratio). Without a face: the band along the top and the two
    // side bands of the upper 60 % (a driver sits in the middle, hands low). With a face: the
    // whole frame but the face, the neck and the tracked hands; the hands and forearms not yet
    // tracked are a few per cent of it, too little to outweigh the face's own share of their
    // chroma, while a wall or a piece of furniture in a skin-like colour is far more common
    // there than on the face.
    void learnBackground(const cv::Mat& ycc, float sx, float sy, const cv::Rect* faceRect) {
        const int gw = ycc.cols, gh = ycc.rows;
        cv::Mat bg;
        if (!faceRect) {
            bg = cv::Mat::zeros(ycc.size(), CV_8UC1);
            const int band = std::max(2, gw / 7);
            bg(cv::Rect(0, 0, gw, std::max(2, gh / 8))).setTo(255);
            const int sideH = std::max(2, gh * 6 / 10);
            bg(cv::Rect(0, 0, band, sideH)).setTo(255);
            bg(cv::Rect(gw - band, 0, band, sideH)).setTo(255);
        } else {
            bg = cv::Mat(ycc.size(), CV_8UC1, cv::Scalar(255));
            const float fx = static_cast<float>(faceRect->x), fy = static_cast<float>(faceRect->y);
            const float fw = static_cast<float>(faceRect->width), fh = static_cast<float>(faceRect->height);
            const cv::Point c(static_cast<int>((fx + 0.5f * fw) / sx), static_cast<int>((fy + 0.5f * fh) / sy));
            cv::ellipse(bg, c, cv::Size(static_cast<int>(0.9f * fw / sx) + 1, static_cast<int>(0.9f * fh / sy) + 1),
                        0, 0, 360, 0, cv::FILLED);
            // The neck, below the face.
            cv::rectangle(bg, cv::Point(static_cast<int>((fx + 0.1f * fw) / sx), c.y),
                          cv::Point(static_cast<int>((fx + 0.9f * fw) / sx), static_cast<int>((fy + 2.2f * fh) / sy)), 0, cv::FILLED);
        }
        for (const HandTrack& t : hands)
            if (t.active) cv::circle(bg, cv::Point(static_cast<int>(t.pos.x / sx), static_cast<int>(t.pos.y / sy)), static_cast<int>(2.5f * t.r / sx) + 1, 0, cv::FILLED);
        skin.setBackground(ycc, bg);
    }

    static cv::Mat reducedYCrCb(const cv::Mat& img, int gw) {
        const int gh = std::max(8, static_cast<int>(std::lround(gw * static_cast<double>(img.rows) / img.cols)));
        cv::Mat cells, ycc;
        cv::resize(img, cells, cv::Size(gw, gh), 0, 0, cv::INTER_NEAREST);
        cv::cvtColor(cells, ycc, cv::COLOR_BGR2YCrCb);
        return ycc;
    }

    // Fallback face finder: the topmost large skin blob (a driver's face is above the hands).
    std::optional<cv::Rect> faceFromSkin(const cv::Mat& img) {
        const int gw = 96;
        cv::Mat ycc = reducedYCrCb(img, gw), prob, mask;
        const int gh = ycc.rows;
        if (!skin.learned())
            learnBackground(ycc, static_cast<float>(img.cols) / static_cast<float>(gw), static_cast<float>(img.rows) / static_cast<float>(gh), nullptr);
        skin.backProject(ycc, prob);
        cv::threshold(prob, mask, skinThr() * 2, 255, cv::THRESH_BINARY);
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat());
        cv::Mat labels, stats, cents;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8, CV_32S);
        int best = -1;
        for (int k = 1; k < n; ++k) {
            const int area = stats.at<int>(k, cv::CC_STAT_AREA);
            const int w = stats.at<int>(k, cv::CC_STAT_WIDTH);
            if (area < gw * gh / 200 || w < 4) continue;
            // A face is a small part of a driver's frame: a blob as wide as half the frame or
            // covering a sixth of it is the wall or the furniture, not a face.
            if (w > gw / 2 || area > gw * gh / 6 || stats.at<int>(k, cv::CC_STAT_HEIGHT) > gh * 2 / 3) continue;
            if (best < 0 || stats.at<int>(k, cv::CC_STAT_TOP) < stats.at<int>(best, cv::CC_STAT_TOP)) best = k;
        }
        if (best < 0) return std::nullopt;
        // Width of the blob's top part (the face; the neck below is narrower).
        const int top = stats.at<int>(best, cv::CC_STAT_TOP);
        int maxW = 0, sumX = 0, cnt = 0;
        for (int y = top; y < std::min(gh, top + gh / 4); ++y) {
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
        if (cnt == 0 || maxW < 3) return std::nullopt;
        const double sx = static_cast<double>(img.cols) / gw, sy = static_cast<double>(img.rows) / gh;
        const double halfW = 0.5 * maxW * sx;
        const double cx = (static_cast<double>(sumX) / cnt + 0.5) * sx;
        const double h = 2.6 * halfW;
        return cv::Rect(static_cast<int>(cx - halfW), static_cast<int>(top * sy), static_cast<int>(2 * halfW),
                        static_cast<int>(h)) &
               cv::Rect(0, 0, img.cols, img.rows);
    }

    bool acquireFace(const cv::Mat& img, std::int64_t frameIndex) {
        if (frameIndex - lastDetectorFrame < s.detectorRetryFrames && framesSeen > 1) return false;
        lastDetectorFrame = frameIndex;
        std::optional<cv::Rect> rect = detector.detect(img);
        bool fromHaar = rect.has_value();
        if (!rect) rect = faceFromSkin(img);
        if (!rect || rect->width < 6 || rect->height < 6) return false;
        // The skin model comes from the inner face (cheeks, forehead, nose): the central part of
        // the detected rectangle, away from hair and background.
        const cv::Rect inner(rect->x + rect->width / 4, rect->y + rect->height / 4 + (fromHaar ? 0 : rect->height / 10),
                             rect->width / 2, rect->height / 2);
        if (!skin.learn(img, inner)) return false;
        {
            const int gw = 96;
            const cv::Mat ycc = reducedYCrCb(img, gw);
            learnBackground(ycc, static_cast<float>(img.cols) / static_cast<float>(gw), static_cast<float>(img.rows) / static_cast<float>(ycc.rows), &*rect);
        }
        const float r = 0.5f * static_cast<float>(std::sqrt(rect->width * (fromHaar ? rect->width * 1.25 : rect->height * 0.8)));
        startFace({static_cast<float>(rect->x) + 0.5f * static_cast<float>(rect->width),
                   static_cast<float>(rect->y) + 0.5f * static_cast<float>(rect->height) * (fromHaar ? 1.0f : 0.85f)},
                  std::max(4.0f, r));
        // Settle on the skin blob before the hands are searched for.
        for (int k = 0; k < 3; ++k) trackFace(img, true);
        return face.active;
    }

    // The forearm as the chain draws it: capsules between consecutive rings, continued one ring
    // beyond the last (the forearm goes on towards the elbow).
    static void appendArm(std::vector<Competitor>& c, const HandTrack& t) {
        for (std::size_t k = 0; k < t.rings.size(); ++k) {
            const SupportRing& r = t.rings[k];
            cv::Point2f next;
            if (k + 1 < t.rings.size()) {
                next = {t.rings[k + 1].x, t.rings[k + 1].y};
            } else {
                const cv::Point2f prev = k > 0 ? cv::Point2f{t.rings[k - 1].x, t.rings[k - 1].y} : t.pos;
                next = cv::Point2f{r.x, r.y} + (cv::Point2f{r.x, r.y} - prev);
            }
            c.push_back({{r.x, r.y}, r.radius, next});
        }
    }

    // The face and, below it, the neck (skin too: a hand passing in front of the chin must not
    // stay on it). The neck runs down the face's axis, so it turns with the roll.
    void appendFace(std::vector<Competitor>& c, float scale = 1.0f) const {
        if (!face.active) return;
        c.push_back({face.pos, face.r * scale});
        const float t = face.roll * static_cast<float>(CV_PI) / 180.0f;
        const cv::Point2f down(-std::sin(t), std::cos(t));
        c.push_back({face.pos + down * (1.1f * face.r), 0.5f * face.r, face.pos + down * (2.2f * face.r)});
    }

    std::vector<Competitor> handCompetitors(int except, bool withOtherHand = true) const {
        std::vector<Competitor> c;
        for (int h = 0; h < 2; ++h) {
            if (!hands[static_cast<std::size_t>(h)].active) continue;
            const HandTrack& t = hands[static_cast<std::size_t>(h)];
            if (h != except && withOtherHand) c.push_back({t.pos, t.r});
            appendArm(c, t);
        }
        return c;
    }

    void trackFace(const cv::Mat& img, bool acquiring) {
        if (!face.active) return;
        const cv::Point2f pred = face.pos + face.vel;
        Window& w = scratch_[0]; sampleWindow(w, img, skin, pred, s.faceWindowScale * face.r, s.gridSize, skinThr(), Edges::None);
        std::vector<Competitor> others;
        bool handOver = false;
        for (const HandTrack& h : hands)
            if (h.active) {
                others.push_back({h.pos, h.r});
                if (dist(h.pos, pred) < face.r + 0.6f * h.r) handOver = true;
            }
        const Measurement m = measurePart(w, pred, face.r, 1.25f, others, 1.0f, 0.0f, acquiring ? 6 : 3, false);
        if (!m.valid || m.area < 0.3f * static_cast<float>(CV_PI) * face.r * face.r) {
            face.vel *= 0.5f;
            if (++face.missFrames > s.maxOccludedFrames || acquiring) {
                face = FaceTrack{};
                return;
            }
            face.state = TrackState::Occluded;
            face.conf = 0.2f;
            return;
        }
        face.missFrames = 0;
        if (handOver && !acquiring) {
            // A hand in front of the face: hold the face still (faces move slowly) rather than let
            // the hand's skin drag it; keep the roll.
            face.vel = {0, 0};
            face.state = TrackState::Occluded;
            face.conf = 0.4f;
            return;
        }
        const cv::Point2f prev = face.pos;
        face.pos = m.p;
        face.vel = acquiring ? cv::Point2f{0, 0} : 0.5f * face.vel + 0.5f * (face.pos - prev) * 0.5f;
        // Equivalent radius from the second moments (robust to the holes of eyes and mouth): a uniform
        // ellipse with semi-axes a, b has variances a^2/4, b^2/4, so sqrt(ab) = 2 (l1 l2)^(1/4).
        const double det = std::max(0.0, m.mu20 * m.mu02 - m.mu11 * m.mu11);
        const float rMeas = static_cast<float>(2.0 * std::pow(det, 0.25));
        if (rMeas > 2.0f && std::isfinite(rMeas)) face.r = acquiring ? rMeas : 0.85f * face.r + 0.15f * rMeas;
        // Bounded by the detection (a lean changes the size by about 1.3 at most) and by the
        // frame: skin chroma leaking into the background must not grow the face without end.
        face.r = std::clamp(face.r, 0.6f * face.rStart,
                            std::min(1.6f * face.rStart, 0.25f * static_cast<float>(std::min(img.cols, img.rows))));
        // Roll: the eye line when both eyes are seen, else the blob's major axis.
        std::optional<float> roll = eyeLineRoll(w, face.pos, face.r, face.roll);
        if (roll && std::abs(angleDiffDeg(*roll, face.roll)) > 40.0f && !acquiring) roll.reset();
        if (!roll && elongation(m.mu20, m.mu02, m.mu11) > 1.08f) roll = uprightRollDeg(m.mu20, m.mu02, m.mu11);
        if (roll) face.roll = acquiring ? *roll : face.roll + 0.6f * angleDiffDeg(*roll, face.roll);
        if (face.calFrames < 10 && !acquiring) {
            face.rCal = face.calFrames == 0 ? face.r : 0.8f * face.rCal + 0.2f * face.r;
            ++face.calFrames;
        }
        face.state = TrackState::Tracking;
        face.conf = std::clamp(m.ownFill * 1.3f, 0.0f, 1.0f);
        // Slow adaptation of the skin model to lighting, from the inner face only.
        if (!acquiring && s.skinAdaptRate > 0 && framesSeen % s.skinAdaptFrames == 0 && w.valid()) {
            cv::Mat inner = cv::Mat::zeros(w.ycc.size(), CV_8UC1);
            const cv::Point c(static_cast<int>((face.pos.x - static_cast<float>(w.roi.x)) / w.cellX),
                              static_cast<int>((face.pos.y - static_cast<float>(w.roi.y)) / w.cellY));
            cv::circle(inner, c, std::max(1, static_cast<int>(0.55f * face.r / w.cellX)), 255, cv::FILLED);
            skin.adaptFromYCrCb(w.ycc, inner, s.skinAdaptRate);
        }
    }

    // ---------------------------------------------------------------------------------------
    // Hands: acquisition
    // ---------------------------------------------------------------------------------------
    void startHand(int h, cv::Point2f palm, cv::Point2f forearmTowards, float r) {
        HandTrack& t = hands[static_cast<std::size_t>(h)];
        HandShapeClassifier keep = t.shape;
        keep.resetState();
        const float rCal = t.rCal;
        t = HandTrack{};
        t.shape = keep;
        t.active = true;
        t.state = TrackState::Tracking;
        t.pos = palm;
        t.r = r;
        t.rCal = rCal;
        t.calFrames = rCal > 0 ? 10 : 0;
        t.conf = 0.5f;
        t.rings = straightChain(palm, r, forearmTowards, s.ringsPerArm, s.ringRadiusScale * r);
        t.elbow = t.rings.empty() ? forearmTowards : cv::Point2f{t.rings.back().x, t.rings.back().y};
    }

    void acquireHands(const cv::Mat& img) {
        if (!face.active) return;
        const bool needR = !hands[0].active, needL = !hands[1].active;
        if (!needR && !needL) return;
        const int gw = 96;
        const int gh = std::max(8, static_cast<int>(std::lround(gw * static_cast<double>(img.rows) / img.cols)));
        const float sx = static_cast<float>(img.cols) / static_cast<float>(gw), sy = static_cast<float>(img.rows) / static_cast<float>(gh);
        cv::Mat cells, ycc, prob, mask;
        cv::resize(img, cells, cv::Size(gw, gh), 0, 0, cv::INTER_NEAREST);
        cv::cvtColor(cells, ycc, cv::COLOR_BGR2YCrCb);
        skin.backProject(ycc, prob);
        cv::threshold(prob, mask, skinThr(), 255, cv::THRESH_BINARY);
        // Remove what is already explained: the face with its neck, the tracked hand and its arm.
        auto toCell = [&](cv::Point2f p) { return cv::Point(static_cast<int>(p.x / sx), static_cast<int>(p.y / sy)); };
        cv::ellipse(mask, toCell(face.pos), cv::Size(static_cast<int>(1.35f * face.r / sx), static_cast<int>(1.5f * face.r / sy)),
                    face.roll * -1.0, 0, 360, 0, cv::FILLED);
        cv::rectangle(mask, toCell(face.pos + cv::Point2f(-0.9f * face.r, 0)), toCell(face.pos + cv::Point2f(0.9f * face.r, 2.4f * face.r)),
                      0, cv::FILLED);
        for (const HandTrack& t : hands) {
            if (!t.active) continue;
            cv::circle(mask, toCell(t.pos), static_cast<int>(1.6f * t.r / sx) + 1, 0, cv::FILLED);
            for (const SupportRing& ring : t.rings)
                cv::circle(mask, toCell({ring.x, ring.y}), static_cast<int>(1.3f * ring.radius / sx) + 1, 0, cv::FILLED);
            if (!t.rings.empty()) {
                // The forearm goes on past the last ring to the elbow: not a new hand either.
                const SupportRing& last = t.rings.back();
                const cv::Point2f dir = unit(cv::Point2f{last.x, last.y} - t.pos);
                const cv::Point2f end = cv::Point2f{last.x, last.y} + dir * (4.0f * last.radius);
                cv::line(mask, toCell({last.x, last.y}), toCell(end), 0, std::max(1, static_cast<int>(3.0f * last.radius / sx)));
            }
        }
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat());
        cv::Mat labels, stats, cents;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, cents, 8, CV_32S);
        const float rGuess = hands[0].rCal > 0 ? hands[0].rCal : (hands[1].rCal > 0 ? hands[1].rCal : 0.45f * face.r);
        const float minArea = 0.8f * static_cast<float>(CV_PI) * rGuess * rGuess / (sx * sy);
        struct Cand {
            cv::Point2f palm, towards;
            float area;
            float side;  // image x relative to the face
        };
        std::vector<Cand> cands;
        for (int k = 1; k < n; ++k) {
            const float area = static_cast<float>(stats.at<int>(k, cv::CC_STAT_AREA));
            if (area < minArea) continue;
            const cv::Point2f cen((static_cast<float>(cents.at<double>(k, 0)) + 0.5f) * sx,
                                  (static_cast<float>(cents.at<double>(k, 1)) + 0.5f) * sy);
            // The blob is forearm + hand (the sleeve ends it at the elbow). Of its two ends along
            // the principal axis, the hand is the one nearer the body's working area in front of
            // the chest: elbows hang outwards, hands hold the wheel or rest near the lap.
            const cv::Rect bb(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                              stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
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
                    const cv::Point2f p((static_cast<float>(x) + 0.5f) * sx, (static_cast<float>(y) + 0.5f) * sy);
                    const float proj = (p - cen).dot(axis);
                    if (proj < pMin) { pMin = proj; eMin = p; }
                    if (proj > pMax) { pMax = proj; eMax = p; }
                }
            const cv::Point2f lap = face.pos + cv::Point2f(0, 5.0f * face.r);
            const cv::Point2f far = dist(eMin, lap) < dist(eMax, lap) ? eMin : eMax;
            const cv::Point2f inward = unit(cen - far);
            const float blobLen = dist(far, cen);
            const cv::Point2f palm = far + inward * std::min(rGuess, blobLen);
            // The forearm direction: along the blob when a forearm is seen beyond the palm;
            // otherwise (a sleeve over it) the anatomical default, down and out to the side.
            const int side = cen.x < face.pos.x ? (s.mirrored ? 1 : 0) : (s.mirrored ? 0 : 1);
            const cv::Point2f towards = blobLen > 1.5f * rGuess
                                            ? cen + inward * rGuess
                                            : palm + unit(cv::Point2f(0.5f * sideSign(side), 1.0f)) * (4.0f * rGuess);
            cands.push_back({palm, towards, area, cen.x - face.pos.x});
        }
        std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.area > b.area; });
        std::array<bool, 2> used{false, false};
        std::vector<bool> taken(cands.size(), false);
        // First by side (right hand on the image's left when unmirrored), then anything left.
        for (int h = 0; h < 2; ++h) {
            if (hands[static_cast<std::size_t>(h)].active) continue;
            for (std::size_t c = 0; c < cands.size(); ++c) {
                if (taken[c]) continue;
                const bool bothLost = needR && needL;
                if (bothLost && cands[c].side * sideSign(h) < 0) continue;
                startHand(h, cands[c].palm, cands[c].towards, rGuess);
                taken[c] = true;
                used[static_cast<std::size_t>(h)] = true;
                break;
            }
        }
        for (int h = 0; h < 2; ++h)
            if (used[static_cast<std::size_t>(h)]) {
                // Settle the new hand on its blob within this frame.
                trackHand(img, h, true);
            }
    }

    // ---------------------------------------------------------------------------------------
    // Hands: tracking
    // ---------------------------------------------------------------------------------------
    // True when p is closer than reach + ringScale ring radii to one of the arm's support rings.
    static bool nearRings(cv::Point2f p, const HandTrack& arm, float reach, float ringScale = 1.0f) {
        return std::any_of(arm.rings.begin(), arm.rings.end(), [&](const SupportRing& ring) {
            return dist(p, {ring.x, ring.y}) < reach + ringScale * ring.radius;
        });
    }

    // Luma of `area` of the frame on a kMotionGrid x kMotionGrid grid (nearest neighbour).
    static void sampleLuma(const cv::Mat& img, cv::Rect area, cv::Mat& luma) {
        cv::Mat cells;
        resizeNearest(img(area), cells, cv::Size(kMotionGrid, kMotionGrid));
        cv::cvtColor(cells, luma, cv::COLOR_BGR2GRAY);
    }

    // The patch is kept only while the hand is within two R1 of lying on the other forearm (it is
    // used from the first frame it lies there): elsewhere it would cost a few us for nothing.
    void keepMotionPatchNearTheOtherArm(const cv::Mat& img, int h) {
        HandTrack& t = hands[static_cast<std::size_t>(h)];
        const HandTrack& o = hands[static_cast<std::size_t>(1 - h)];
        t.motionLuma.release();
        if (!t.active || !o.active || !nearRings(t.pos, o, 3.0f * t.r)) return;
        const float half = kMotionHalf * t.r;
        const cv::Rect want(cvRound(t.pos.x - half), cvRound(t.pos.y - half), cvRound(2 * half), cvRound(2 * half));
        t.motionArea = want & cv::Rect(0, 0, img.cols, img.rows);
        if (t.motionArea != want || want.width < kMotionGrid / 2) return;  // at the frame's edge, or tiny
        sampleLuma(img, t.motionArea, t.motionLuma);
    }

    // Beyond the paper: the hand's own motion since the last frame, the median displacement of the
    // corners of its luma (outline, knuckles, creases) within R1 of its centre, followed by
    // OpenCV's pyramidal Lucas-Kanade. Unlike the skin centroid it does not care whose skin lies
    // under the hand: a hand moving over the other, still forearm moves, the forearm does not.
    // Nothing when fewer than four corners are found or followed.
    std::optional<cv::Point2f> handMotion(const cv::Mat& img, const HandTrack& t) const {
        if (t.motionLuma.empty()) return std::nullopt;
        cv::Mat now;
        sampleLuma(img, t.motionArea, now);
        const float cell = static_cast<float>(t.motionArea.width) / kMotionGrid;
        cv::Mat mask = cv::Mat::zeros(kMotionGrid, kMotionGrid, CV_8UC1);
        cv::circle(mask, cv::Point(kMotionGrid / 2, kMotionGrid / 2), cvRound(t.r / cell), 255, cv::FILLED);
        std::vector<cv::Point2f> before, after;
        cv::goodFeaturesToTrack(t.motionLuma, before, 24, 0.02, 2.0, mask);
        if (before.size() < 4) return std::nullopt;
        std::vector<std::uint8_t> ok;
        std::vector<float> err;
        cv::calcOpticalFlowPyrLK(t.motionLuma, now, before, after, ok, err, cv::Size(9, 9), 2);
        std::vector<float> dx, dy;
        for (std::size_t i = 0; i < before.size(); ++i)
            if (ok[i]) {
                dx.push_back(after[i].x - before[i].x);
                dy.push_back(after[i].y - before[i].y);
            }
        if (dx.size() < 4) return std::nullopt;
        auto median = [](std::vector<float>& v) {
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
            return v[v.size() / 2];
        };
        return cv::Point2f(median(dx), median(dy)) * cell;
    }

    void trackHand(const cv::Mat& img, int h, bool acquiring) {
        HandTrack& t = hands[static_cast<std::size_t>(h)];
        if (!t.active) return;
        const HandTrack& o = hands[static_cast<std::size_t>(1 - h)];
        cv::Point2f pred = t.pos + t.vel;
        const bool touchingOther = o.active && dist(pred, o.pos) < 1.0f * (t.r + o.r);
        // Over the other forearm (Fig. 7, 1-b) the skin under the hand is that arm's too: its rings
        // claim it as soon as the estimate lags the hand by about R1, and the skin centroid then
        // settles on one of the forearms. There the hand's own motion (handMotion) predicts it and
        // the skin measurement only nudges it (kOverArmPull).
        const bool onOtherArm = o.active && !touchingOther && !acquiring && nearRings(t.pos, o, t.r);
        bool moving = false;  // predicted by handMotion
        if (onOtherArm) {
            if (const auto moved = handMotion(img, t)) {
                pred = t.pos + *moved;
                moving = true;
            }
        }
        const bool nearOther = o.active && dist(pred, o.pos) < 1.0f * (t.r + o.r);
        const bool nearFace = face.active && dist(pred, face.pos) < face.r + 0.8f * t.r;
        Window& w = scratch_[1]; sampleWindow(w, img, skin, pred, s.handWindowScale * t.r, s.gridSize, skinThr(),
                                      nearFace || nearOther ? Edges::ContourAndLuma : Edges::Contour, true);
        // Two hands on top of each other (Fig. 7, 1-a): the cells cannot be split between them, and
        // letting them compete deadlocks each estimate on the other's path. Both then read the
        // merged blob and lean on their motion prediction; identities are checked when they part.
        t.overlapFrames = nearOther ? t.overlapFrames + 1 : 0;
        std::vector<Competitor> others = handCompetitors(h, true);
        appendFace(others);
        Measurement m = measurePart(w, pred, t.r, 1.3f, others, s.colorWeight, s.edgeWeight, acquiring ? 8 : 3, true,
                                    s.palmWeight);
        const float diskArea = static_cast<float>(CV_PI) * t.r * t.r;
        if (!m.valid || m.area < 0.2f * diskArea) {
            // No own skin: predicted (occluded) for a while, then lost and searched for again.
            t.pos = pred;
            t.vel *= nearOther && t.overlapFrames < 20 ? 1.0f : 0.7f;
            t.conf = 0.1f;
            t.state = TrackState::Occluded;
            t.shape.updateUnknown();
            t.histValid = false;
            // Hidden behind something that can hide a hand (the other hand or arm, the face):
            // occluded, predicted, for up to maxOccludedFrames. Gone with nothing in front of it
            // (out of the picture, dropped to the lap): lost after a few frames, and searched for.
            const bool occluder = nearOther || nearFace || (o.active && nearRings(pred, o, t.r, 1.5f));
            const int limit = occluder ? s.maxOccludedFrames : 4;
            if (++t.missFrames > limit || acquiring) {
                t.active = false;
                t.state = TrackState::Lost;
                t.rings.clear();
            }
            return;
        }
        t.missFrames = 0;
        const cv::Point2f prev = t.pos;
        const bool ambiguous = nearOther || (nearFace && m.fill > 0.85f);
        if (ambiguous && !acquiring) {
            // Two skin parts overlap: the split of the cells between them is uncertain, so the
            // motion prediction weighs as much as the measurement and the velocity is kept.
            if (nearOther) {
                // Crossing hands pass through each other within a few frames: pure prediction then.
                // A hand that stays on the other one (resting on its arm) is measured again,
                // gently, so that the estimate does not drift away on a dying velocity.
                const float kOverlapPull = t.overlapFrames < kPureOverlapFrames ? 0.0f : 0.7f;
                t.pos = pred + kOverlapPull * (m.p - pred);
                if (t.overlapFrames >= 20) t.vel *= 0.9f;
                t.state = TrackState::Occluded;
                t.conf = 0.3f;
            } else {
                t.pos = 0.5f * pred + 0.5f * m.p;
                t.state = TrackState::Tracking;
                t.conf = 0.4f;
            }
        } else {
            t.pos = moving ? pred + kOverArmPull * (m.p - pred) : m.p;
            t.vel = acquiring ? cv::Point2f{0, 0} : 0.6f * t.vel + 0.4f * (t.pos - prev);
            t.state = TrackState::Tracking;
            t.conf = std::clamp(m.ownFill * 1.4f, 0.0f, 1.0f);
            // R1 follows the part's size: equivalent radius of its own skin (palm + finger bases).
            const float rMeas = std::sqrt(m.area / static_cast<float>(CV_PI));
            float rNew = acquiring ? rMeas : 0.85f * t.r + 0.15f * rMeas;
            if (t.rCal > 0) rNew = std::clamp(rNew, 0.7f * t.rCal, 1.8f * t.rCal);
            t.r = std::max(2.0f, rNew);
            if (!acquiring && t.calFrames < 10) {
                t.rCal = t.calFrames == 0 ? t.r : 0.8f * t.rCal + 0.2f * t.r;
                ++t.calFrames;
            }
        }
        // Hand shape from the distribution of the hand's own contour cells.
        if (!ambiguous && !moving && !m.ownMask.empty()) {
            t.lastHist = maskShapeHistogram(m.ownMask);
            // Finger reach, measured from the palm's inscribed disk away from the forearm.
            float reach = 0.0f;
            if (m.palmRadiusCells > 0.0f) {
                const cv::Point2f toArm = t.rings.empty() ? cv::Point2f(0, 1) : cv::Point2f{t.rings[0].x, t.rings[0].y} - t.pos;
                const cv::Point2f pc((m.palmCentre.x + 0.5f - static_cast<float>(w.roi.x)) / w.cellX - 0.5f,
                                     (m.palmCentre.y + 0.5f - static_cast<float>(w.roi.y)) / w.cellY - 0.5f);
                reach = fingerReach(m.ownMask, pc, m.palmRadiusCells, cv::Point2f(-toArm.x / w.cellX, -toArm.y / w.cellY));
            }
            const HandShape before = t.shape.hysteresis().shape();
            const HandShape now = t.shape.update(t.lastHist, reach);
            if (t.shape.hysteresis().changed() && before != HandShape::Unknown)
                events.push_back({h == 0 ? PartId::RightHand : PartId::LeftHand,
                                  now == HandShape::Fist ? ShapeEvent::Kind::Press : ShapeEvent::Kind::Release,
                                  framesSeen});
        } else {
            t.shape.updateUnknown();
            t.histValid = false;
        }
        if (!acquiring && !nearOther && !nearFace && t.state == TrackState::Tracking) followArmToItsEnd(img, t, o);
    }

    // Beyond the paper: a hand is where its arm ends. An estimate that slid back onto its own
    // forearm (a hand crossing the other forearm, Fig. 7, 1-b) sits on skin that runs on, away from
    // its chain, across the other forearm to the real hand. When that run is longer than any
    // finger reaches (kArmEndTrigger R1), the hand is moved to its end. The run is sampled along a
    // line in the frame, three samples across, and must not reach the face, the neck or the other
    // hand (skin too) or run out of the frame or the search.
    void followArmToItsEnd(const cv::Mat& img, HandTrack& t, const HandTrack& o) {
        if (t.rings.empty()) return;
        const cv::Point2f u = unit(t.pos - cv::Point2f{t.rings[0].x, t.rings[0].y});
        if (!(std::abs(u.x) + std::abs(u.y) > 0.0f)) return;
        const cv::Point2f n(-u.y, u.x);
        const float step = 0.25f * t.r;
        const int steps = static_cast<int>(kArmEndSearch / 0.25f);
        cv::Mat samples(1, 3 * steps, CV_8UC3, cv::Scalar(0, 0, 0));
        std::vector<bool> usable(static_cast<std::size_t>(steps), false);
        for (int k = 0; k < steps; ++k) {
            const cv::Point2f q = t.pos + u * (step * static_cast<float>(k + 1));
            bool ok = true;
            for (int a = -1; a <= 1; ++a) {
                const cv::Point2f p = q + n * (0.35f * t.r * static_cast<float>(a));
                const int x = cvRound(p.x), y = cvRound(p.y);
                if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) { ok = false; continue; }
                samples.at<cv::Vec3b>(0, 3 * k + a + 1) = img.at<cv::Vec3b>(y, x);
            }
            if (face.active && (dist(q, face.pos) < 1.3f * face.r ||
                                (std::abs(q.x - face.pos.x) < 0.6f * face.r && q.y > face.pos.y && q.y < face.pos.y + 2.4f * face.r)))
                ok = false;
            if (o.active && dist(q, o.pos) < 1.3f * o.r) ok = false;
            usable[static_cast<std::size_t>(k)] = ok;
        }
        cv::Mat ycc;
        cv::cvtColor(samples, ycc, cv::COLOR_BGR2YCrCb);
        int run = 0;
        for (int k = 0; k < steps; ++k) {
            if (!usable[static_cast<std::size_t>(k)]) return;  // stopped by something else: no decision
            int skinCount = 0;
            for (int a = 0; a < 3; ++a) {
                const cv::Vec3b c = ycc.at<cv::Vec3b>(0, 3 * k + a);
                skinCount += skin.probability(c[0], c[1], c[2]) > skinThr();
            }
            if (skinCount < 2) break;
            run = k + 1;
        }
        if (run == steps) return;  // runs on out of the search: not a clear end
        const float reach = step * static_cast<float>(run);
        if (reach < kArmEndTrigger * t.r) return;
        // The run ends at the finger tips or the knuckles: the palm is about one R1 back.
        t.pos += u * (reach - t.r);
        t.vel = {0, 0};
    }

    // Eq. 4 chain: each ring measures its own skin centroid (X2') in a small window, then is
    // pulled back to touch its parent. Beyond the paper, the forearm is treated as rigid: the
    // rings' measurements vote (weighted by their skin mass) for one forearm direction, which may
    // turn by at most kMaxTurnDeg per frame, and the rings are placed along it. Left free, a ring
    // that catches skin of the hand itself wraps round the hand and then steals the hand's pixels.
    void trackRings(const cv::Mat& img, int h) {
        keepMotionPatchNearTheOtherArm(img, h);
        HandTrack& t = hands[static_cast<std::size_t>(h)];
        if (!t.active || t.rings.empty()) return;
        constexpr float kMaxTurnDeg = 30.0f;
        constexpr float kMaxElbowDeg = 70.0f;
        const std::size_t n = t.rings.size();
        const cv::Point2f mid{t.rings[n / 2].x, t.rings[n / 2].y};
        const cv::Point2f u0 = unit(mid - t.pos);
        const float r2 = t.rings[0].radius;
        const float len = 2.0f * r2 * static_cast<float>(n);
        // One window over the whole forearm (not one per ring): the rings' X2' all come from it.
        const cv::Point2f centre = t.pos + u0 * (t.r + 0.5f * len);
        Window& w = scratch_[2]; sampleWindow(w, img, skin, centre, 0.5f * len + 2.0f * r2, 24, skinThr(), Edges::None);
        std::vector<Competitor> others;
        others.push_back({t.pos, 1.3f * t.r});
        for (int g = 0; g < 2; ++g) {
            const HandTrack& u = hands[static_cast<std::size_t>(g)];
            if (!u.active || g == h) continue;
            others.push_back({u.pos, u.r});
            appendArm(others, u);
        }
        appendFace(others);
        cv::Point2f vote(0, 0);
        double mass = 0;
        if (w.valid()) {
            const cv::Point2f nrm(-u0.y, u0.x);
            for (int j = 0; j < w.skin.rows; ++j) {
                const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
                for (int i = 0; i < w.skin.cols; ++i) {
                    if (!sk[i]) continue;
                    const cv::Point2f q(w.fx(i), w.fy(j));
                    const cv::Point2f d = q - t.pos;
                    const float along = d.dot(u0), perp = std::abs(d.dot(nrm));
                    if (along < t.r || along > t.r + len + r2 || perp > 2.5f * r2) continue;
                    bool taken = false;
                    for (const Competitor& c : others)
                        if (c.dist2(q) < c.r * c.r) {
                            taken = true;
                            break;
                        }
                    if (taken) continue;
                    vote += unit(d);
                    mass += 1.0;
                }
            }
            mass *= static_cast<double>(w.cellX * w.cellY) / (r2 * r2);
        }
        // No forearm seen (a sleeve over it, or out of the picture): the chain keeps its direction.
        cv::Point2f u = mass > 0.5 ? unit(vote, u0) : u0;
        t.chainMass = static_cast<float>(mass);
        u = limitTurn(u, u0, kMaxTurnDeg);
        // Topology: the forearm leads from the hand to its own elbow, which moves slowly; a chain
        // that points away from it has been captured by the other arm (Fig. 7, 1-b and 2-a).
        const cv::Point2f toElbow = t.elbow - t.pos;
        if (std::hypot(toElbow.x, toElbow.y) > t.r) u = limitTurn(u, unit(toElbow), kMaxElbowDeg);
        // Eq. 4 down the chain, each ring's X2' taken on the forearm's line.
        std::vector<cv::Point2f> onLine;
        float d = t.r;
        for (std::size_t k = 0; k < n; ++k) {
            d += 2.0f * t.rings[k].radius;
            onLine.push_back(t.pos + u * d);
        }
        relaxChain(t.pos, t.r, t.rings, onLine, u);
    }

    // ---------------------------------------------------------------------------------------
    // Overlap bookkeeping and elbow anchors (Fig. 7 cases 1-a, 1-b)
    // ---------------------------------------------------------------------------------------
    void resolveIdentities() {
        HandTrack& a = hands[0];
        HandTrack& b = hands[1];
        if (!a.active || !b.active) {
            mergedFrames = 0;
            return;
        }
        const float d = dist(a.pos, b.pos);
        if (d < 1.2f * (a.r + b.r)) {
            ++mergedFrames;
            sinceSeparated = 0;
            return;
        }
        if (mergedFrames == 0) {
            // Clear of each other: remember where each chain ends (towards the elbow).
            for (HandTrack* t : {&a, &b})
                if (!t->rings.empty() && t->chainMass > 1.5f)
                    t->elbow = 0.9f * t->elbow + 0.1f * cv::Point2f{t->rings.back().x, t->rings.back().y};
            return;
        }
        // Just separated after overlapping. (A check that swapped the hands when each continued
        // into the other's forearm was tried and removed: with a hand lying on the other arm, the
        // skin next to it is that arm, and the check swapped correct identities.)
        ++sinceSeparated;
        if (sinceSeparated >= 3) mergedFrames = 0;
    }

    // ---------------------------------------------------------------------------------------
    // One frame
    // ---------------------------------------------------------------------------------------
    MotionFrame run(const cv::Mat& frame, std::int64_t frameIndex, double timeS) {
        events.clear();
        MotionFrame out;
        out.frameIndex = frameIndex;
        out.timeS = std::isfinite(timeS) ? timeS : 0.0;
        for (PartId id : kAllParts) out[id].part = id;
        const cv::Mat* imgp = prepare(frame);
        ++framesSeen;
        if (!imgp) {
            markAllLost(out);
            return out;
        }
        const cv::Mat& img = *imgp;
        if (frameSize != img.size()) {
            // A new resolution: positions are meaningless in the new frame. Start again but keep
            // the skin model (the person did not change).
            const bool keepSkin = skin.learned();
            SkinModel kept = skin;
            resetAll();
            if (keepSkin) skin = kept;
            frameSize = img.size();
        }
        try {
            if (!face.active) acquireFace(img, frameIndex);
            else trackFace(img, false);
            for (int h = 0; h < 2; ++h) trackHand(img, h, false);
            for (int h = 0; h < 2; ++h) trackRings(img, h);
            resolveIdentities();
            acquireHands(img);
            if (!face.active) {
                for (HandTrack& t : hands) t.active = false;
            }
        } catch (const cv::Exception& e) {
            inputMsg = std::string("tracker: OpenCV error, parts reset: ") + e.what();
            resetAll();
        }
        fill(out);
        return out;
    }

    void markAllLost(MotionFrame& out) const {
        for (PartId id : kAllParts) {
            out[id].state = TrackState::Lost;
            out[id].confidence = 0.0f;
        }
    }

    void fill(MotionFrame& out) const {
        PartEstimate& f = out[PartId::Face];
        if (face.active) {
            f.state = face.state;
            f.x = face.pos.x;
            f.y = face.pos.y;
            f.radius = face.r;
            f.z = zFromRadius(face.r, face.rCal > 0 ? face.rCal : face.r);
            f.confidence = face.conf;
            f.rollDeg = face.roll;
        }
        for (int h = 0; h < 2; ++h) {
            const HandTrack& t = hands[static_cast<std::size_t>(h)];
            PartEstimate& e = out[h == 0 ? PartId::RightHand : PartId::LeftHand];
            if (!t.active) continue;
            e.state = t.state;
            e.x = t.pos.x;
            e.y = t.pos.y;
            e.radius = t.r;
            e.z = zFromRadius(t.r, t.rCal > 0 ? t.rCal : t.r);
            e.confidence = t.conf;
            e.shape = t.shape.hysteresis().shape();
            out.chains[static_cast<std::size_t>(h)] = t.rings;
        }
    }
};

Tracker::Tracker(const TrackerSettings& settings) : impl_(new Impl(settings)) {}
Tracker::~Tracker() { delete impl_; }

MotionFrame Tracker::track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) {
    return impl_->run(frame, frameIndex, timeS);
}

void Tracker::reset() {
    impl_->resetAll();
    impl_->frameSize = {};
    impl_->framesSeen = 0;
}

bool Tracker::seedFace(const cv::Mat& frame, cv::Rect faceRect) {
    const cv::Mat* img = impl_->prepare(frame);
    if (!img) return false;
    const cv::Rect r = faceRect & cv::Rect(0, 0, img->cols, img->rows);
    if (r.width < 4 || r.height < 4) return false;
    const cv::Rect inner(r.x + r.width / 4, r.y + r.height / 4, std::max(1, r.width / 2), std::max(1, r.height / 2));
    if (!impl_->skin.learn(*img, inner)) return false;
    impl_->frameSize = img->size();
    impl_->startFace({static_cast<float>(r.x) + 0.5f * static_cast<float>(r.width),
                      static_cast<float>(r.y) + 0.5f * static_cast<float>(r.height)},
                     0.5f * std::sqrt(static_cast<float>(r.width * r.height)));
    return true;
}

bool Tracker::calibrateShape(PartId hand, HandShape shape) {
    if (hand == PartId::Face || shape == HandShape::Unknown) return false;
    HandTrack& t = impl_->hands[hand == PartId::RightHand ? 0 : 1];
    if (!t.active || !t.histValid) return false;
    for (HandTrack& u : impl_->hands) u.shape.setTemplate(shape, t.lastHist);
    return true;
}

const std::vector<ShapeEvent>& Tracker::shapeEvents() const { return impl_->events; }
const std::string& Tracker::faceDetectorMessage() const { return impl_->detector.message(); }
const std::string& Tracker::inputMessage() const { return impl_->inputMsg; }

}  // namespace hd
