#include "tracker/PartMeasurement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "tracker/Centroid.h"
#include "tracker/PointMath.h"

namespace hd {

namespace {

// A competitor as the cells meet it: its segment and radius squared computed once, and the box
// outside which its normalised distance exceeds `reach2` (there it wins no cell that counts).
struct CompetitorZone {
    cv::Point2f p, ab;
    float l2, r2;
    float x0, x1, y0, y1;  ///< pixels
    float normDist2(cv::Point2f q) const { return segmentDist2(q, p, ab, l2) / r2; }
};

CompetitorZone zoneOf(const Competitor& c, float reach2) {
    CompetitorZone z;
    z.p = c.p;
    z.ab = c.axis();
    z.l2 = z.ab.dot(z.ab);
    z.r2 = c.r * c.r;
    // One pixel to spare: the box only skips the distance where it cannot be within reach.
    const float pad = std::sqrt(reach2) * c.r + 1.0f;
    const cv::Point2f q = c.p + z.ab;
    z.x0 = std::min(c.p.x, q.x) - pad;
    z.x1 = std::max(c.p.x, q.x) + pad;
    z.y0 = std::min(c.p.y, q.y) - pad;
    z.y1 = std::max(c.p.y, q.y) + pad;
    return z;
}

}  // namespace

// The competitors do not move during the iterations, so each cell's best competitor distance is
// computed once (for skin and edge cells near the start only), and competitors that cannot win
// any cell of the window are dropped first. A cell counts out to a normalised distance of
// maxD (the shape mask: shapeMaskReachR1), so a competitor farther than that from a cell is the
// same to it as none, and is not measured there.
Measurement measurePart(const SearchWindow& w, cv::Point2f start, float r, float maxD,
                        const std::vector<Competitor>& others, float wc, float we, int iterations, bool wantMask,
                        const TrackerTuning& tuning, float palmWeight) {
    const float shapeReach = tuning.shapeMaskReachR1;
    Measurement m;
    if (!w.valid() || !(r > tuning.minPartRadiusPx) || !std::isfinite(start.x) || !std::isfinite(start.y)) return m;
    // The centre moves less than r/2 over the iterations; the shape mask looks further out, to the
    // finger tips.
    const float reach =
        std::max(maxD + tuning.measureReachMarginR, wantMask ? shapeReach + tuning.measureReachMarginR : 0.0f) * r;
    const cv::Rect2f box(start.x - reach, start.y - reach, 2 * reach, 2 * reach);
    const float max2 = maxD * maxD;
    const float cellReach2 = std::max(max2, wantMask ? shapeReach * shapeReach : 0.0f);
    thread_local std::vector<CompetitorZone> near;
    near.clear();
    for (const Competitor& c : others) {
        // Nearest point of the competitor to the box, against the box's farthest reach of self.
        const cv::Point2f q(std::clamp(c.p.x, box.x, box.x + box.width), std::clamp(c.p.y, box.y, box.y + box.height));
        float d2 = c.dist2(q);
        if (c.capsule()) {
            const cv::Point2f q2(std::clamp(c.b.x, box.x, box.x + box.width),
                                 std::clamp(c.b.y, box.y, box.y + box.height));
            d2 = std::min(d2, c.dist2(q2));
            const cv::Point2f mid = 0.5f * (c.p + c.b);
            const cv::Point2f q3(std::clamp(mid.x, box.x, box.x + box.width),
                                 std::clamp(mid.y, box.y, box.y + box.height));
            d2 = std::min(d2, c.dist2(q3));
        }
        if (d2 < (maxD * tuning.competitorCullScale * c.r) * (maxD * tuning.competitorCullScale * c.r))
            near.push_back(zoneOf(c, cellReach2));
    }
    // The cells that can count, once: skin or edge cells within reach of the start, in row order,
    // each with the squared normalised distance of its nearest competitor (a cell counts for self
    // only where self is nearer). The iterations then visit these cells only, plus the disk's
    // cells for the fill, instead of the whole window every time.
    const int cols = w.skin.cols, rows = w.skin.rows;
    struct Cell {
        float limit2;
        int column;
        bool skin, core, edge;
    };
    thread_local std::vector<Cell> cells;
    thread_local std::vector<int> rowStart;  // cells of row j: [rowStart[j], rowStart[j + 1])
    thread_local std::vector<float> xs, ys;  // frame x of column i, y of row j
    thread_local std::vector<const CompetitorZone*> inRow;  // the competitors whose zone spans the row
    cells.clear();
    rowStart.assign(static_cast<std::size_t>(rows) + 1, 0);
    xs.resize(static_cast<std::size_t>(cols));
    ys.resize(static_cast<std::size_t>(rows));
    for (int i = 0; i < cols; ++i) xs[static_cast<std::size_t>(i)] = w.fx(i);
    for (int j = 0; j < rows; ++j) ys[static_cast<std::size_t>(j)] = w.fy(j);
    for (int j = 0; j < rows; ++j) {
        rowStart[static_cast<std::size_t>(j)] = static_cast<int>(cells.size());
        const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
        const std::uint8_t* co = w.core.ptr<std::uint8_t>(j);
        const std::uint8_t* e = w.edge.empty() ? nullptr : w.edge.ptr<std::uint8_t>(j);
        const float py = ys[static_cast<std::size_t>(j)];
        if (std::abs(py - start.y) > reach) continue;
        inRow.clear();
        for (const CompetitorZone& z : near)
            if (py >= z.y0 && py <= z.y1) inRow.push_back(&z);
        for (int i = 0; i < cols; ++i) {
            if (!sk[i] && !(e && e[i])) continue;
            const cv::Point2f q(xs[static_cast<std::size_t>(i)], py);
            if (std::abs(q.x - start.x) > reach) continue;
            float best = std::numeric_limits<float>::max();
            for (const CompetitorZone* z : inRow)
                if (q.x >= z->x0 && q.x <= z->x1) best = std::min(best, z->normDist2(q));
            cells.push_back({best, i, sk[i] != 0, co[i] != 0, e && e[i]});
        }
    }
    rowStart[static_cast<std::size_t>(rows)] = static_cast<int>(cells.size());
    cv::Point2f x = start;
    const float cellArea = w.cellX * w.cellY;
    const float r2 = r * r;
    const float rowReach2 = cellReach2 * r2;
    // The masks are gathered on the last pass only. A part that converges early gets one more
    // pass at its converged centre for them (without it a hand held still had no shape mask);
    // that pass changes nothing else of the measurement.
    bool finalPass = false, extraPass = false;
    int coreX0 = cols, coreX1 = -1, coreY0 = rows, coreY1 = -1;  // the palm cells' bounding box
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
            const float py = ys[static_cast<std::size_t>(j)];
            const float dy = py - x.y;
            if (dy * dy > rowReach2) continue;
            if (dy * dy <= r2) {
                // The disk's cells in this row are one run of columns (dx * dx grows with |dx|);
                // the run is bracketed with a cell to spare and each cell still tested exactly.
                const float half = std::sqrt(r2 - dy * dy);
                const float from = std::floor((x.x - half - xs[0]) / w.cellX) - 1.0f;
                const float to = std::ceil((x.x + half - xs[0]) / w.cellX) + 1.0f;
                const int i0 = static_cast<int>(std::clamp(from, 0.0f, static_cast<float>(cols)));
                const int i1 = static_cast<int>(std::clamp(to, -1.0f, static_cast<float>(cols - 1)));
                const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
                for (int i = i0; i <= i1; ++i) {
                    const float dx = xs[static_cast<std::size_t>(i)] - x.x;
                    if (dx * dx + dy * dy <= r2) {
                        ++diskCells;
                        if (sk[i]) ++diskSkin;
                    }
                }
            }
            const int kEnd = rowStart[static_cast<std::size_t>(j) + 1];
            for (int k = rowStart[static_cast<std::size_t>(j)]; k < kEnd; ++k) {
                const Cell& cell = cells[static_cast<std::size_t>(k)];
                const int i = cell.column;
                const float px = xs[static_cast<std::size_t>(i)];
                const float dx = px - x.x;
                const float d2 = (dx * dx + dy * dy) / r2;
                if (cell.limit2 < d2) continue;
                if (d2 > max2) {
                    if (last && wantMask && cell.skin && d2 <= shapeReach * shapeReach)
                        m.ownMask.at<std::uint8_t>(j, i) = 255;
                    continue;
                }
                if (cell.core) {
                    col.add(px, py);
                    if (last && wantMask) {
                        m.coreMask.at<std::uint8_t>(j, i) = 255;
                        coreX0 = std::min(coreX0, i);
                        coreX1 = std::max(coreX1, i);
                        coreY0 = std::min(coreY0, j);
                        coreY1 = std::max(coreY1, j);
                    }
                }
                if (cell.skin) {
                    ++skinCount;
                    sxx += dx * dx;
                    syy += dy * dy;
                    sxy += dx * dy;
                    if (d2 <= 1.0f) ++diskOwn;
                    if (last && wantMask) m.ownMask.at<std::uint8_t>(j, i) = 255;
                }
                if (cell.edge) edg.add(px, py);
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
        const float wcEff = m.fill > tuning.allSkinFill ? wc * tuning.allSkinColorScale : wc;
        const auto blended = blendCentroids(c, ec, wcEff, we);
        if (!blended || c.mass < tuning.minSkinCells || skinCount < tuning.minSkinCells) {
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
        const float sl = length(step.x, step.y);
        if (sl > tuning.maxStepR * r) step *= tuning.maxStepR * r / sl;
        x += step;
        if (sl < tuning.convergedStepCells * w.cellX) finalPass = true;
    }
    m.p = x;
    if (wantMask && m.valid && palmWeight > 0.0f && coreX1 >= 0) {
        // Palm prior (beyond the paper): the centre of the largest disk inside the hand's own palm
        // cells, i.e. the peak of their distance transform. Fingers held together make the hand a
        // paddle whose centroid sits between palm and finger tips; the palm is its widest part.
        // The transform runs on the palm cells' box with one empty cell around it: a 3x3 chamfer
        // distance is a shortest path, and every path out of the box crosses that ring of zeros,
        // so inside it the distances are those of the whole window.
        const cv::Rect palmBox =
            cv::Rect(cv::Point(coreX0 - 1, coreY0 - 1), cv::Point(coreX1 + 2, coreY1 + 2)) & cv::Rect(0, 0, cols, rows);
        cv::Mat dt;
        cv::distanceTransform(m.coreMask(palmBox), dt, cv::DIST_L2, 3);
        double maxV = 0;
        cv::minMaxLoc(dt, nullptr, &maxV);
        if (maxV >= tuning.minPalmRadiusCells) {
            CentroidAccumulator peak;
            for (int j = 0; j < dt.rows; ++j) {
                const float* d = dt.ptr<float>(j);
                for (int i = 0; i < dt.cols; ++i)
                    if (d[i] >= tuning.palmPeakFraction * static_cast<float>(maxV))
                        peak.add(xs[static_cast<std::size_t>(i + palmBox.x)],
                                 ys[static_cast<std::size_t>(j + palmBox.y)], d[i]);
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

}  // namespace hd
