#include "sim/Track.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/JsonFile.h"
#include "common/TextFile.h"

namespace hd {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxCoordinateM = 10000.0;  ///< control points within +-10 km of the origin
constexpr double kMaxLapM = 100000.0;        ///< a lap of at most 100 km (sample count stays bounded)

double wrapAngle(double a) {
    while (a > kPi) a -= 2.0 * kPi;
    while (a <= -kPi) a += 2.0 * kPi;
    return a;
}

// Centripetal Catmull-Rom (alpha = 0.5) between p1 and p2, evaluated with the Barry-Goldman pyramid.
// Centripetal parameterisation never forms cusps or self-loops inside a segment, unlike the uniform
// one, which matters where control points are unevenly spaced (a hairpin after a long straight).
glm::dvec2 catmullRom(const glm::dvec2& p0, const glm::dvec2& p1, const glm::dvec2& p2, const glm::dvec2& p3,
                      double u) {
    auto knot = [](double t, const glm::dvec2& a, const glm::dvec2& b) {
        const glm::dvec2 d = b - a;
        return t + std::sqrt(std::max(std::sqrt(d.x * d.x + d.y * d.y), 1e-9));
    };
    const double t0 = 0.0;
    const double t1 = knot(t0, p0, p1);
    const double t2 = knot(t1, p1, p2);
    const double t3 = knot(t2, p2, p3);
    const double t = t1 + (t2 - t1) * u;
    const glm::dvec2 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
    const glm::dvec2 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
    const glm::dvec2 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
    const glm::dvec2 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
    const glm::dvec2 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
    return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Loading
// ---------------------------------------------------------------------------------------------

std::filesystem::path trackPath(const std::filesystem::path& dataDir, std::string_view name) {
    return dataDir / "assets" / "tracks" / (std::string(name) + ".json");
}

std::expected<Track, std::string> Track::load(const std::filesystem::path& file) {
    const auto text = readTextFile(file, "cannot open the track file");
    if (!text) return std::unexpected(text.error());
    return fromJson(*text, file.string());
}

std::expected<Track, std::string> Track::fromJson(std::string_view text, std::string_view source) {
    using nlohmann::json;
    const std::string src(source);
    auto fail = [&](const std::string& why) { return std::unexpected(src + ": " + why); };
    auto parsed = parseJson(text, src);
    if (!parsed) return std::unexpected(parsed.error());
    const json& j = *parsed;
    if (!j.is_object()) return fail("expected a JSON object at the top level");

    TrackDefinition def;
    auto number = [&](const json& v, const std::string& field, double& out) -> std::optional<std::string> {
        if (!v.is_number()) return "field '" + field + "': expected a number";
        out = v.get<double>();
        if (!std::isfinite(out)) return "field '" + field + "': expected a finite number";
        return std::nullopt;
    };
    bool havePoints = false;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const json& v = it.value();
        std::optional<std::string> err;
        if (key == "name") {
            if (!v.is_string()) err = "field 'name': expected a string";
            else def.name = v.get<std::string>();
        } else if (key == "width") {
            double w = 0;
            err = number(v, key, w);
            def.halfWidth = w / 2.0;
        } else if (key == "kerb_width") err = number(v, key, def.kerbWidth);
        else if (key == "grass_width") err = number(v, key, def.grassWidth);
        else if (key == "barrier_height") err = number(v, key, def.barrierHeight);
        else if (key == "sample_spacing") err = number(v, key, def.sampleSpacing);
        else if (key == "checkpoints") {
            if (!v.is_array()) err = "field 'checkpoints': expected an array of lap fractions";
            else {
                def.checkpointFractions.clear();
                for (std::size_t i = 0; i < v.size() && !err; ++i) {
                    double f = 0;
                    err = number(v[i], "checkpoints[" + std::to_string(i) + "]", f);
                    def.checkpointFractions.push_back(f);
                }
            }
        } else if (key == "points") {
            havePoints = true;
            if (!v.is_array()) err = "field 'points': expected an array of [x, z] or [x, z, banking_deg]";
            else {
                for (std::size_t i = 0; i < v.size() && !err; ++i) {
                    const json& p = v[i];
                    const std::string field = "points[" + std::to_string(i) + "]";
                    if (!p.is_array() || p.size() < 2 || p.size() > 3) {
                        err = "field '" + field + "': expected [x, z] or [x, z, banking_deg]";
                        break;
                    }
                    TrackControlPoint cp;
                    err = number(p[0], field + ".x", cp.xz.x);
                    if (!err) err = number(p[1], field + ".z", cp.xz.y);
                    // The samples are floats and the lap is resampled every few metres: coordinates
                    // of 1e200 m gave an infinite lap that was accepted.
                    if (!err && (std::abs(cp.xz.x) > kMaxCoordinateM || std::abs(cp.xz.y) > kMaxCoordinateM))
                        err = "field '" + field + "': expected x and z within -" + fmt(kMaxCoordinateM) + ".." +
                              fmt(kMaxCoordinateM) + " m";
                    if (!err && p.size() == 3) {
                        double deg = 0;
                        err = number(p[2], field + ".banking_deg", deg);
                        cp.bankingRad = deg * kPi / 180.0;
                    }
                    def.points.push_back(cp);
                }
            }
        } else {
            err = "unknown field " + quotedKey(key) +
                  " (expected name, width, kerb_width, grass_width, barrier_height, sample_spacing, checkpoints, points)";
        }
        if (err) return fail(*err);
    }
    if (!havePoints) return fail("missing field 'points'");
    auto track = fromDefinition(std::move(def));
    if (!track) return fail(track.error());
    return track;
}

// ---------------------------------------------------------------------------------------------
// Geometry
// ---------------------------------------------------------------------------------------------

std::expected<Track, std::string> Track::fromDefinition(TrackDefinition def) {
    const auto& pts = def.points;
    const std::size_t n = pts.size();
    if (n < 4) return std::unexpected("field 'points': expected at least 4 control points, got " + std::to_string(n));
    if (!(def.halfWidth >= 1.5 && def.halfWidth <= 20.0))
        return std::unexpected("field 'width': expected 3..40 m, got " + fmt(2 * def.halfWidth));
    if (!(def.kerbWidth >= 0.0 && def.kerbWidth <= 5.0))
        return std::unexpected("field 'kerb_width': expected 0..5 m, got " + fmt(def.kerbWidth));
    if (!(def.grassWidth >= 0.5 && def.grassWidth <= 50.0))
        return std::unexpected("field 'grass_width': expected 0.5..50 m, got " + fmt(def.grassWidth));
    if (!(def.barrierHeight >= 0.3 && def.barrierHeight <= 5.0))
        return std::unexpected("field 'barrier_height': expected 0.3..5 m, got " + fmt(def.barrierHeight));
    if (!(def.sampleSpacing >= 0.25 && def.sampleSpacing <= 10.0))
        return std::unexpected("field 'sample_spacing': expected 0.25..10 m, got " + fmt(def.sampleSpacing));
    for (std::size_t i = 0; i < def.checkpointFractions.size(); ++i) {
        const double f = def.checkpointFractions[i];
        const double prev = i == 0 ? 0.0 : def.checkpointFractions[i - 1];
        if (!(f > prev && f < 1.0))
            return std::unexpected("field 'checkpoints[" + std::to_string(i) + "]': expected increasing lap fractions in (0, 1), got " + fmt(f));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 d = pts[(i + 1) % n].xz - pts[i].xz;
        if (std::sqrt(d.x * d.x + d.y * d.y) < 0.5)
            return std::unexpected("field 'points[" + std::to_string(i) + "]': closer than 0.5 m to the next control point");
        if (std::abs(pts[i].bankingRad) > 20.0 * kPi / 180.0)
            return std::unexpected("field 'points[" + std::to_string(i) + "]': banking must be within +-20 deg");
    }

    // Dense polyline through the spline, with the banking interpolated linearly per segment.
    constexpr int kSub = 256;
    std::vector<glm::dvec2> dense;
    std::vector<double> denseBank;
    dense.reserve(n * kSub + 1);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p0 = pts[(i + n - 1) % n].xz;
        const auto& p1 = pts[i].xz;
        const auto& p2 = pts[(i + 1) % n].xz;
        const auto& p3 = pts[(i + 2) % n].xz;
        for (int k = 0; k < kSub; ++k) {
            const double u = static_cast<double>(k) / kSub;
            dense.push_back(catmullRom(p0, p1, p2, p3, u));
            denseBank.push_back(pts[i].bankingRad + (pts[(i + 1) % n].bankingRad - pts[i].bankingRad) * u);
        }
    }
    dense.push_back(dense.front());
    denseBank.push_back(denseBank.front());
    std::vector<double> cum(dense.size(), 0.0);
    for (std::size_t i = 1; i < dense.size(); ++i) {
        const glm::dvec2 d = dense[i] - dense[i - 1];
        cum[i] = cum[i - 1] + std::sqrt(d.x * d.x + d.y * d.y);
    }

    if (!(cum.back() <= kMaxLapM))
        return std::unexpected("field 'points': the lap is " + fmt(std::round(cum.back())) + " m long (expected at most " +
                               fmt(kMaxLapM) + " m)");
    Track t;
    t.length_ = cum.back();
    const auto count = static_cast<std::size_t>(std::max(16.0, std::round(t.length_ / def.sampleSpacing)));
    t.spacing_ = t.length_ / static_cast<double>(count);

    // Even arc-length resampling of the dense polyline.
    std::vector<glm::dvec2> pos(count);
    std::vector<double> bank(count);
    std::size_t j = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double s = t.spacing_ * static_cast<double>(i);
        while (j + 2 < cum.size() && cum[j + 1] < s) ++j;
        const double seg = cum[j + 1] - cum[j];
        const double f = seg > 0 ? (s - cum[j]) / seg : 0.0;
        pos[i] = dense[j] + (dense[j + 1] - dense[j]) * f;
        bank[i] = denseBank[j] + (denseBank[j + 1] - denseBank[j]) * f;
    }

    std::vector<double> heading(count);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::dvec2 d = pos[(i + 1) % count] - pos[(i + count - 1) % count];
        heading[i] = std::atan2(d.x, d.y);  // yaw convention of CarState.h: 0 faces +Z, +90 deg faces +X
    }
    const double barrier = def.halfWidth + def.kerbWidth + def.grassWidth;
    t.samples_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        TrackSample& smp = t.samples_[i];
        smp.s = t.spacing_ * static_cast<double>(i);
        smp.position = glm::vec3(static_cast<float>(pos[i].x), 0.0f, static_cast<float>(pos[i].y));
        const double h = heading[i];
        smp.tangent = glm::vec3(static_cast<float>(std::sin(h)), 0.0f, static_cast<float>(std::cos(h)));
        smp.left = glm::vec3(smp.tangent.z, 0.0f, -smp.tangent.x);  // up x tangent
        // Yaw grows when the road bends left (towards +X from +Z), so d(yaw)/ds is the signed curvature.
        const double dh = wrapAngle(heading[(i + 1) % count] - heading[(i + count - 1) % count]);
        smp.curvature = static_cast<float>(dh / (2.0 * t.spacing_));
        smp.bankingRad = static_cast<float>(bank[i]);
        smp.halfWidth = static_cast<float>(def.halfWidth);
        smp.kerbWidth = static_cast<float>(def.kerbWidth);
        smp.barrierOffset = static_cast<float>(barrier);
    }
    // The barriers are offset curves of the centre line; inside a bend tighter than the offset they
    // would fold over themselves, so such a track is rejected rather than silently broken. Curvature
    // from three samples is noisy, so allow for it with a small margin.
    for (const TrackSample& smp : t.samples_) {
        if (std::abs(smp.curvature) * barrier > 0.95)
            return std::unexpected("the bend at s = " + fmt(std::round(smp.s)) + " m has radius " +
                                   fmt(std::round(10.0 / std::abs(smp.curvature)) / 10.0) +
                                   " m, tighter than the barrier offset " + fmt(barrier) +
                                   " m (expected gentler bends or narrower run-off)");
    }
    for (double f : def.checkpointFractions) t.checkpoints_.push_back(f * t.length_);
    t.def_ = std::move(def);
    return t;
}

double Track::wrappedDelta(double a, double b) const {
    double d = std::fmod(b - a, length_);
    if (d > length_ / 2) d -= length_;
    if (d <= -length_ / 2) d += length_;
    return d;
}

TrackSample Track::sampleAt(double s) const {
    double w = std::fmod(s, length_);
    if (w < 0) w += length_;
    const double x = w / spacing_;
    auto i = static_cast<std::size_t>(x);
    if (i >= samples_.size()) i = samples_.size() - 1;
    const float f = static_cast<float>(x - static_cast<double>(i));
    const TrackSample& a = samples_[i];
    const TrackSample& b = samples_[(i + 1) % samples_.size()];
    TrackSample out = a;
    out.s = w;
    out.position = a.position + (b.position - a.position) * f;
    glm::vec3 tan = a.tangent + (b.tangent - a.tangent) * f;
    const float len = std::sqrt(tan.x * tan.x + tan.z * tan.z);
    out.tangent = len > 0 ? tan / len : a.tangent;
    out.left = glm::vec3(out.tangent.z, 0.0f, -out.tangent.x);
    out.curvature = a.curvature + (b.curvature - a.curvature) * f;
    out.bankingRad = a.bankingRad + (b.bankingRad - a.bankingRad) * f;
    return out;
}

glm::vec3 Track::surfacePoint(double s, double lateral) const {
    const TrackSample c = sampleAt(s);
    const auto l = static_cast<float>(lateral);
    return c.position + c.left * (l * std::cos(c.bankingRad)) + glm::vec3(0, -l * std::sin(c.bankingRad), 0);
}

Surface Track::surfaceAt(double s, float lateral) const {
    const TrackSample c = sampleAt(s);
    const float a = std::abs(lateral);
    if (a <= c.halfWidth) return Surface::Asphalt;
    if (a <= c.halfWidth + c.kerbWidth) return Surface::Kerb;
    return Surface::Grass;
}

TrackProjection Track::project(const glm::vec3& p, const TrackProjection* hint, std::size_t hintWindow) const {
    const std::size_t n = samples_.size();
    auto evalSegment = [&](std::size_t i, double& dist2, TrackProjection& out) {
        const TrackSample& a = samples_[i];
        const TrackSample& b = samples_[(i + 1) % n];
        const double ax = a.position.x, az = a.position.z;
        const double ex = b.position.x - ax, ez = b.position.z - az;
        const double px = p.x - ax, pz = p.z - az;
        const double len2 = ex * ex + ez * ez;
        double u = len2 > 0 ? (px * ex + pz * ez) / len2 : 0.0;
        u = std::clamp(u, 0.0, 1.0);
        const double dx = px - u * ex, dz = pz - u * ez;
        dist2 = dx * dx + dz * dz;
        const double len = std::sqrt(len2);
        // Left of the segment direction (ex, ez) is (ez, -ex) (up x tangent).
        const double lat = len > 0 ? (dx * ez - dz * ex) / len : 0.0;
        out.index = i;
        out.s = a.s + u * spacing_;
        if (out.s >= length_) out.s -= length_;
        out.lateral = static_cast<float>(lat);
    };
    auto search = [&](std::size_t first, std::size_t count, std::size_t& bestK) {
        TrackProjection best;
        double bestD = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t i = (first + k) % n;
            double d2 = 0;
            TrackProjection cand;
            evalSegment(i, d2, cand);
            if (d2 < bestD) {
                bestD = d2;
                best = cand;
                bestK = k;
            }
        }
        return best;
    };
    if (hint && hint->index < n) {
        const std::size_t half = std::max<std::size_t>(hintWindow, 2) % n;
        const std::size_t window = std::min<std::size_t>(2 * half + 1, n);
        const std::size_t first = (hint->index + n - half) % n;
        std::size_t k = 0;
        TrackProjection local = search(first, window, k);
        // A minimum strictly inside the window is the local answer; at the edge the car moved further
        // than the window (a reset) and the whole lap is searched.
        if (k > 0 && k + 1 < window) return local;
    }
    std::size_t k = 0;
    return search(0, n, k);
}

}  // namespace hd
