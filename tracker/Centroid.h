#pragma once
// Centroid: the paper's Eq. 1-3 as free functions. A part's centre blends the centroid of its
// skin-colour pixels (Eq. 1) with the centroid of its edge (contour) pixels (Eq. 2):
//   Xp = (wc * Xc + we * Xe) / (wc + we)                                             (Eq. 3)

#include <optional>

#include <opencv2/core/types.hpp>
#include <opencv2/core/mat.hpp>

namespace hd {

/// A centroid with the number of pixels (or total weight) it was computed from.
struct Centroid {
    cv::Point2f p{0.0f, 0.0f};  ///< pixels, in the coordinates of the mask it came from
    double mass = 0.0;          ///< number of set pixels (0 = no pixels: p is meaningless)
    bool valid() const { return mass > 0.0; }
};

/// Eq. 1 / Eq. 2: mean position of the non-zero pixels of an 8-bit single-channel mask.
/// An empty mask, or one with no set pixel, gives mass 0. A mask of another type gives mass 0.
Centroid maskCentroid(const cv::Mat& mask);

/// Incremental form used inside the search windows: add pixels one at a time.
struct CentroidAccumulator {
    double sx = 0.0, sy = 0.0, n = 0.0;
    void add(float x, float y, float w = 1.0f) {
        sx += static_cast<double>(x) * w;
        sy += static_cast<double>(y) * w;
        n += w;
    }
    Centroid result() const {
        if (n <= 0.0) return {};
        return {{static_cast<float>(sx / n), static_cast<float>(sy / n)}, n};
    }
};

/// Eq. 3. When only one centroid is valid it is returned alone; when neither is (or both weights
/// are <= 0) the result is empty. Negative weights count as 0.
std::optional<cv::Point2f> blendCentroids(const Centroid& colour, const Centroid& edge, float wc, float we);

/// z from apparent size: r / rCalibrated (1 at calibration, > 1 nearer). Returns 1 when
/// rCalibrated <= 0 or either value is not finite.
float zFromRadius(float r, float rCalibrated);

/// Wraps an angle in degrees into (-180, 180].
float wrapAngleDeg(float deg);
/// Signed smallest difference a - b, degrees, in (-180, 180].
float angleDiffDeg(float a, float b);

/// In-plane rotation of an elongated, upright blob (a face) from its second central moments:
/// the tilt of its major axis away from the image vertical, degrees, + = counter-clockwise as
/// seen in the image (y down), in (-90, 90]. mu20, mu02, mu11 as cv::Moments gives them.
/// A blob with no preferred axis (mu20 == mu02, mu11 == 0) gives 0.
float uprightRollDeg(double mu20, double mu02, double mu11);

/// Elongation of the same blob: major / minor axis ratio (>= 1; 1 for a disk or degenerate input).
float elongation(double mu20, double mu02, double mu11);

}  // namespace hd
