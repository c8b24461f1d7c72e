#pragma once
// Track: a closed circuit defined as data (assets/tracks/<name>.json) and everything derived from it.
//
// The centre line is a closed centripetal Catmull-Rom spline through the control points, resampled at
// even arc-length spacing. Arc length s runs from the start/finish line (the first control point) in
// the direction of travel (the order of the control points). The cross-section, from the centre out
// on either side: asphalt (halfWidth), kerb (kerbWidth), grass run-off, then a barrier at
// barrierOffset. The road lies on y = 0 unless banked; banking tilts the cross-section about the
// centre line.
//
// The physics, the renderer and the autopilot all read the same samples, so the mesh you see is the
// ground the car drives on: build road, kerb, grass and barrier strips from samples() with
// surfacePoint(s, lateral) at lateral = +-halfWidth, +-(halfWidth + kerbWidth), +-barrierOffset
// (exactly what Simulation does for the collision mesh), and draw the start/finish line at s = 0 and
// the checkpoints at checkpoints() from surfacePoint(s, -halfWidth) to surfacePoint(s, +halfWidth).
// The file format is documented in assets/tracks/README.md.

#include <cstddef>
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "sim/Surface.h"

namespace hd {

/// One control point of the centre line, as written in the track file.
struct TrackControlPoint {
    glm::dvec2 xz{0.0};      ///< position on the ground plane, metres (world x, world z)
    double bankingRad = 0.0; ///< cross-section tilt here, radians, + = left edge lower (suits a left-hand bend)
};

/// The track file's content, validated. Plain data; Track derives the geometry from it.
struct TrackDefinition {
    std::string name;                          ///< display name
    std::vector<TrackControlPoint> points;     ///< closed loop, in driving order, >= 4 points
    double halfWidth = 5.0;                    ///< asphalt half width, m (road is 2*halfWidth wide)
    double kerbWidth = 1.0;                    ///< kerb strip width beyond the asphalt, m
    double grassWidth = 6.0;                   ///< grass run-off beyond the kerb, m; the barrier stands at its outer edge
    double barrierHeight = 1.0;                ///< m
    double sampleSpacing = 1.0;                ///< target distance between centre-line samples, m
    std::vector<double> checkpointFractions{0.25, 0.5, 0.75};  ///< checkpoints as fractions of a lap, in (0,1), increasing
};

/// One evenly spaced sample of the centre line.
struct TrackSample {
    double s = 0.0;                 ///< arc length from the start/finish line, m, [0, length)
    glm::vec3 position{0.0f};       ///< centre of the road surface, world, m
    glm::vec3 tangent{0, 0, 1};     ///< unit, horizontal, direction of travel
    glm::vec3 left{1, 0, 0};        ///< unit, horizontal, to the driver's left (up x tangent)
    float curvature = 0.0f;         ///< 1/m, + = bending left; radius = 1/|curvature|
    float bankingRad = 0.0f;        ///< cross-section tilt, radians, + = left edge lower
    float halfWidth = 5.0f;         ///< asphalt half width, m
    float kerbWidth = 1.0f;         ///< kerb width beyond the asphalt, m
    float barrierOffset = 12.5f;    ///< centre line to barrier face, m; grass fills the gap to the kerb
};

/// Where a point lies relative to the centre line.
struct TrackProjection {
    double s = 0.0;            ///< arc length of the nearest centre-line point, m, [0, length)
    float lateral = 0.0f;      ///< signed horizontal distance from the centre line, m, + = left
    std::size_t index = 0;     ///< sample at or just before s (a hint for the next query)
};

class Track {
public:
    /// Loads and validates a track file; the error names the file, the field and what was expected.
    static std::expected<Track, std::string> load(const std::filesystem::path& file);
    /// Same, from JSON text; `source` names it in error messages.
    static std::expected<Track, std::string> fromJson(std::string_view text, std::string_view source);
    /// Builds the geometry from an already validated definition (tests build tracks in code).
    static std::expected<Track, std::string> fromDefinition(TrackDefinition definition);

    const TrackDefinition& definition() const { return def_; }
    const std::string& name() const { return def_.name; }
    /// Lap length along the centre line, m.
    double length() const { return length_; }
    /// Evenly spaced samples, closed: the last one connects back to the first.
    const std::vector<TrackSample>& samples() const { return samples_; }
    /// Actual spacing of samples(), m (length / count; close to definition().sampleSpacing).
    double sampleSpacing() const { return spacing_; }

    /// The centre line at arc length s (any real s; wraps), interpolated between samples.
    TrackSample sampleAt(double s) const;
    /// Point on the (banked) road surface at arc length s and lateral offset (m, + = left).
    glm::vec3 surfacePoint(double s, double lateral) const;
    /// Surface type at a lateral offset from the centre line.
    Surface surfaceAt(double s, float lateral) const;

    /// Nearest centre-line point to p (y ignored). With a hint (the previous result's index), searches
    /// hintWindow samples either side and so follows the car along the lap; without one, or if the
    /// nearest point is at the edge of the window, searches all samples. Deterministic.
    TrackProjection project(const glm::vec3& p, const TrackProjection* hint = nullptr, std::size_t hintWindow = 16) const;

    /// Arc lengths of the checkpoints in driving order, m, each in (0, length). The start/finish line is at s = 0.
    const std::vector<double>& checkpoints() const { return checkpoints_; }

    /// Signed difference b - a along the lap, wrapped into (-length/2, length/2], m.
    double wrappedDelta(double a, double b) const;

private:
    TrackDefinition def_;
    std::vector<TrackSample> samples_;
    std::vector<double> checkpoints_;
    double length_ = 0.0;
    double spacing_ = 1.0;
};

/// Path of a named track inside the data directory: <dataDir>/assets/tracks/<name>.json.
std::filesystem::path trackPath(const std::filesystem::path& dataDir, std::string_view name);

}  // namespace hd
