#include "render/TrackMesh.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;

class TrackMeshTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto t = Track::load(trackPath(kSource, "default"));
        ASSERT_TRUE(t) << t.error();
        track_ = std::make_unique<Track>(std::move(*t));
        model_ = std::make_unique<ModelData>(buildTrackModel(*track_));
    }
    static const MeshPrimitive* primitive(const char* material) {
        for (const auto& p : model_->meshes.at(0).primitives)
            if (p.material >= 0 && model_->materials[static_cast<std::size_t>(p.material)].name == material) return &p;
        return nullptr;
    }
    static std::unique_ptr<Track> track_;
    static std::unique_ptr<ModelData> model_;
};
std::unique_ptr<Track> TrackMeshTest::track_;
std::unique_ptr<ModelData> TrackMeshTest::model_;

TEST_F(TrackMeshTest, AsphaltLiesOnTheSimulatedRoadSurface) {
    const MeshPrimitive* road = primitive("asphalt");
    ASSERT_NE(road, nullptr);
    ASSERT_GT(road->positions.size(), 100u);
    const float hw = track_->samples()[0].halfWidth;
    TrackProjection hint;
    for (std::size_t i = 0; i < road->positions.size(); i += 7) {
        const glm::vec3 v = road->positions[i];
        hint = track_->project(v, &hint);
        EXPECT_NEAR(std::fabs(hint.lateral), hw, 0.05f) << "vertex " << i;  // road edges
        const glm::vec3 surf = track_->surfacePoint(hint.s, hint.lateral);
        EXPECT_NEAR(v.y, surf.y, 0.02f) << "vertex " << i;
    }
    // Between rows the flat triangles stay close to the curved centre line: the middle of each row
    // pair lies within 10 cm of the road centre (chord sag; the road is 10 m wide and flat, so the
    // tyres never notice).
    for (std::size_t i = 0; i + 3 < road->positions.size(); i += 2) {
        const glm::vec3 mid = 0.25f * (road->positions[i] + road->positions[i + 1] + road->positions[i + 2] + road->positions[i + 3]);
        const TrackProjection p = track_->project(mid);
        EXPECT_LT(std::fabs(p.lateral), 0.1f) << "row " << i / 2;
    }
    for (const auto& n : road->normals) EXPECT_GT(n.y, 0.9f);  // faces up
}

TEST_F(TrackMeshTest, HasEveryPartOfTheCircuit) {
    for (const char* m : {"asphalt", "kerb", "grass", "barrier", "chequer", "gantry", "cone", "leaves", "building", "line_paint"})
        EXPECT_NE(primitive(m), nullptr) << m;
    EXPECT_EQ(model_->images.size(), 5u);
    for (const auto& img : model_->images) EXPECT_EQ(img.rgba.size(), static_cast<std::size_t>(img.width * img.height * 4));
}

TEST_F(TrackMeshTest, BarriersStandAtTheBarrierOffsetAndSceneryIsClear) {
    const MeshPrimitive* walls = primitive("barrier");
    ASSERT_NE(walls, nullptr);
    const float bo = track_->samples()[0].barrierOffset;
    TrackProjection hint;
    for (std::size_t i = 0; i < walls->positions.size(); i += 11) {
        hint = track_->project(walls->positions[i], &hint);
        EXPECT_GE(std::fabs(hint.lateral), bo - 0.05f);
        EXPECT_LE(std::fabs(hint.lateral), bo + 0.35f);
    }
    // No tree inside the barriers anywhere on the lap.
    const MeshPrimitive* trunks = primitive("bark");
    ASSERT_NE(trunks, nullptr);
    for (const auto& v : trunks->positions) EXPECT_GT(std::fabs(track_->project(v).lateral), bo + 3.0f);
}

TEST_F(TrackMeshTest, RowsAreFewOnStraightsAndDenseInBends) {
    const auto rows = trackMeshRows(*track_, {});
    EXPECT_LT(rows.size(), track_->samples().size() / 3);  // far fewer rows than 1 m samples
    EXPECT_EQ(rows.front(), 0u);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_GT(rows[i], rows[i - 1]);
        EXPECT_LE(track_->samples()[rows[i]].s - track_->samples()[rows[i - 1]].s,
                  TrackSceneryOptions{}.maxStraightStepM + track_->sampleSpacing() + 0.01);
    }
}

TEST_F(TrackMeshTest, SameTrackSameModel) {
    const ModelData again = buildTrackModel(*track_);
    EXPECT_EQ(again.triangleCount(), model_->triangleCount());
    EXPECT_EQ(again.meshes[0].primitives.back().positions, model_->meshes[0].primitives.back().positions);
}

}  // namespace
}  // namespace hd
