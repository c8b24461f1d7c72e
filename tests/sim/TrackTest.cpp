#include "sim/Track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "SimTestUtil.h"

namespace hd {
namespace {

constexpr double kPi = std::numbers::pi;

// A circle of radius r driven anticlockwise seen from above (+Y), i.e. turning left.
TrackDefinition circle(double r, int points = 16) {
    TrackDefinition d;
    d.name = "circle";
    d.halfWidth = 4.0;
    d.kerbWidth = 1.0;
    d.grassWidth = 3.0;
    for (int i = 0; i < points; ++i) {
        // Start at (r, 0) heading +Z; turning left (towards +X) means the centre lies at the origin with
        // the car going clockwise in x-z... parameterise so that the heading rotates towards +X.
        const double a = 2 * kPi * i / points;
        d.points.push_back({glm::dvec2(-r * std::cos(a) + r, r * std::sin(a)), 0.0});
    }
    return d;
}

TEST(Track, CircleHasTheRightLengthCurvatureAndFrame) {
    auto t = Track::fromDefinition(circle(50.0));
    ASSERT_TRUE(t) << t.error();
    EXPECT_NEAR(t->length(), 2 * kPi * 50.0, 0.5);
    double spacingErr = 0;
    const auto& s = t->samples();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const glm::vec3 d = s[(i + 1) % s.size()].position - s[i].position;
        spacingErr = std::max(spacingErr, std::abs(static_cast<double>(glm::length(d)) - t->sampleSpacing()));
        // Heading rotates towards +X from +Z: a left-hand bend, positive curvature of 1/50.
        EXPECT_NEAR(s[i].curvature, 1.0 / 50.0, 0.002) << i;
        EXPECT_NEAR(glm::length(s[i].tangent), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(s[i].tangent, s[i].left), 0.0f, 1e-5f);
        // left = up x tangent
        const glm::vec3 expectLeft(s[i].tangent.z, 0.0f, -s[i].tangent.x);
        EXPECT_NEAR(glm::length(s[i].left - expectLeft), 0.0f, 1e-6f);
    }
    EXPECT_LT(spacingErr, 0.01);
    // Starts at the first control point facing +Z.
    EXPECT_NEAR(s[0].position.x, 0.0f, 1e-4f);
    EXPECT_NEAR(s[0].position.z, 0.0f, 1e-4f);
    EXPECT_NEAR(s[0].tangent.z, 1.0f, 1e-3f);
    // Left of the start points at the circle's centre (+X).
    EXPECT_GT(s[0].left.x, 0.99f);
}

TEST(Track, SplinePassesThroughTheControlPoints) {
    auto def = circle(40.0, 12);
    auto t = Track::fromDefinition(def);
    ASSERT_TRUE(t);
    for (const auto& cp : def.points) {
        const TrackProjection p = t->project(glm::vec3(static_cast<float>(cp.xz.x), 0.0f, static_cast<float>(cp.xz.y)));
        EXPECT_LT(std::abs(p.lateral), 0.02f);
    }
}

TEST(Track, ProjectionGivesArcLengthAndSignedLateral) {
    auto t = Track::fromDefinition(circle(50.0));
    ASSERT_TRUE(t);
    const TrackSample a = t->sampleAt(100.0);
    const glm::vec3 p = a.position + a.left * 2.5f;
    const TrackProjection pr = t->project(p);
    EXPECT_NEAR(pr.s, 100.0, 0.05);
    EXPECT_NEAR(pr.lateral, 2.5f, 0.02f);
    const TrackProjection right = t->project(a.position - a.left * 3.0f, &pr);
    EXPECT_NEAR(right.lateral, -3.0f, 0.02f);
    EXPECT_NEAR(right.s, 100.0, 0.05);
    // Wrap-around: s just before the line.
    const TrackProjection wrap = t->project(t->sampleAt(-0.5).position);
    EXPECT_NEAR(wrap.s, t->length() - 0.5, 0.05);
    EXPECT_NEAR(t->wrappedDelta(t->length() - 1.0, 1.0), 2.0, 1e-9);
    EXPECT_NEAR(t->wrappedDelta(1.0, t->length() - 1.0), -2.0, 1e-9);
}

TEST(Track, SurfaceBands) {
    auto t = Track::fromDefinition(circle(50.0));
    ASSERT_TRUE(t);
    EXPECT_EQ(t->surfaceAt(10.0, 0.0f), Surface::Asphalt);
    EXPECT_EQ(t->surfaceAt(10.0, -3.9f), Surface::Asphalt);
    EXPECT_EQ(t->surfaceAt(10.0, 4.5f), Surface::Kerb);
    EXPECT_EQ(t->surfaceAt(10.0, -5.5f), Surface::Grass);
    EXPECT_LT(surfaceProperties(Surface::Grass).friction, surfaceProperties(Surface::Asphalt).friction);
    EXPECT_GT(surfaceProperties(Surface::Grass).rollingResistance, surfaceProperties(Surface::Asphalt).rollingResistance);
}

TEST(Track, BankingTiltsTheCrossSection) {
    auto def = circle(50.0);
    for (auto& p : def.points) p.bankingRad = 5.0 * kPi / 180.0;  // left edge lower
    auto t = Track::fromDefinition(def);
    ASSERT_TRUE(t);
    EXPECT_LT(t->surfacePoint(20.0, 4.0).y, -0.3f);
    EXPECT_GT(t->surfacePoint(20.0, -4.0).y, 0.3f);
    EXPECT_NEAR(t->surfacePoint(20.0, 0.0).y, 0.0f, 1e-6f);
}

TEST(Track, DefinitionErrorsAreClear) {
    TrackDefinition d = circle(50.0);
    d.points.resize(3);
    auto few = Track::fromDefinition(d);
    ASSERT_FALSE(few);
    EXPECT_NE(few.error().find("at least 4 control points"), std::string::npos);

    auto tight = Track::fromDefinition(circle(8.0));  // barrier offset 8 m vs radius 8 m
    ASSERT_FALSE(tight);
    EXPECT_NE(tight.error().find("tighter than the barrier offset"), std::string::npos) << tight.error();

    d = circle(50.0);
    d.checkpointFractions = {0.5, 0.4};
    EXPECT_FALSE(Track::fromDefinition(d));
}

TEST(Track, JsonErrorsNameTheFileAndField) {
    auto e1 = Track::fromJson(R"({"points": [[0,0],[0,10],[10,10]], "widht": 3})", "t.json");
    ASSERT_FALSE(e1);
    EXPECT_NE(e1.error().find("t.json: unknown field 'widht'"), std::string::npos) << e1.error();
    auto e2 = Track::fromJson("{", "t.json");
    ASSERT_FALSE(e2);
    EXPECT_NE(e2.error().find("t.json: line 1, column 2: not valid JSON"), std::string::npos) << e2.error();
    auto e3 = Track::fromJson(R"({"points": [[0,0],[0,"a"]]})", "t.json");
    ASSERT_FALSE(e3);
    EXPECT_NE(e3.error().find("'points[1].z': expected a number"), std::string::npos) << e3.error();
    auto e4 = Track::fromJson(R"({"width": 10})", "t.json");
    ASSERT_FALSE(e4);
    EXPECT_NE(e4.error().find("missing field 'points'"), std::string::npos);
    // Issue 11: overflow and repeated fields, each one line naming the file and the field.
    auto e6 = Track::fromJson(R"({"points": [[0,0],[0,1e400]]})", "t.json");
    ASSERT_FALSE(e6);
    EXPECT_EQ(e6.error(), "t.json: points[1][1] (line 1, column 22): 1e400 does not fit a double (expected a finite number)");
    auto e7 = Track::fromJson(R"({"width": 10, "width": 12, "points": []})", "t.json");
    ASSERT_FALSE(e7);
    EXPECT_NE(e7.error().find("t.json: line 1, column 21: field 'width' appears twice"), std::string::npos) << e7.error();
    // Found probing the float-overflow class the telemetry fuzzer found (corpus:
    // regression_huge_coordinates.json): coordinates of 1e300 m made an infinite lap that was accepted.
    auto e8 = Track::fromJson(R"({"points":[[0,0],[0,1e300],[1e300,1e300],[1e300,0]]})", "t.json");
    ASSERT_FALSE(e8);
    EXPECT_EQ(e8.error(), "t.json: field 'points[1]': expected x and z within -10000..10000 m");
    auto e9 = Track::fromJson(R"({"points":[[-10000,-10000],[-10000,10000],[10000,10000],[10000,-10000],[9000,-10000],[9000,9000],[-9000,9000],[-9000,-10000]],"width":10})", "t.json");
    ASSERT_FALSE(e9);
    EXPECT_NE(e9.error().find("t.json: field 'points': the lap is "), std::string::npos) << e9.error();
    EXPECT_NE(e9.error().find("m long (expected at most 100000 m)"), std::string::npos) << e9.error();
    auto e5 = Track::load("/no/such/track.json");
    ASSERT_FALSE(e5);
    EXPECT_NE(e5.error().find("/no/such/track.json: cannot open"), std::string::npos);
}

TEST(Track, EveryShippedTrackFileLoads) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(test::dataDir() / "assets/tracks")) {
        if (entry.path().extension() != ".json") continue;
        auto t = Track::load(entry.path());
        EXPECT_TRUE(t) << t.error();
        ++count;
    }
    EXPECT_GE(count, 1);
}

TEST(Track, DefaultCircuitHasTheRequiredFeatures) {
    auto t = test::defaultTrack();
    ASSERT_TRUE(t);
    EXPECT_GE(t->length(), 1000.0);
    EXPECT_LE(t->length(), 2000.0);
    const auto& s = t->samples();
    const std::size_t n = s.size();
    // Longest straight: consecutive samples with radius > 400 m.
    double straight = 0, run = 0;
    for (std::size_t i = 0; i < 2 * n; ++i) {
        run = std::abs(s[i % n].curvature) < 1.0f / 400.0f ? run + t->sampleSpacing() : 0.0;
        straight = std::max(straight, run);
    }
    EXPECT_GT(straight, 400.0);
    // Hairpin: somewhere the heading turns more than 150 degrees within 100 m, with radius under 20 m.
    bool hairpin = false;
    for (std::size_t i = 0; i < n && !hairpin; ++i) {
        double turn = 0;
        float tightest = 0;
        for (std::size_t k = 0; k < 100; ++k) {
            turn += s[(i + k) % n].curvature * t->sampleSpacing();
            tightest = std::max(tightest, std::abs(s[(i + k) % n].curvature));
        }
        hairpin = std::abs(turn) > 150.0 * kPi / 180.0 && tightest > 1.0f / 20.0f;
    }
    EXPECT_TRUE(hairpin);
    // Chicane and S-bends: a left and a right bend of radius < 60 m within 80 m of each other, at least twice.
    int switches = 0;
    for (std::size_t i = 0; i < n; i += 5) {
        bool left = false, right = false;
        for (std::size_t k = 0; k < 80; ++k) {
            const float c = s[(i + k) % n].curvature;
            left = left || c > 1.0f / 60.0f;
            right = right || c < -1.0f / 60.0f;
        }
        if (left && right) ++switches;
    }
    EXPECT_GE(switches, 2);
    EXPECT_EQ(t->checkpoints().size(), 3u);
}

}  // namespace
}  // namespace hd
