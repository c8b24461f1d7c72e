// Headless rendering: an EGL surfaceless context (llvmpipe without a GPU) renders the game scene into
// an offscreen framebuffer; the checks are what a person would see, as pixel statistics.

#include <cmath>
#include <memory>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "render/EglContext.h"
#include "render/GameScene.h"
#include "render/ImageIo.h"
#include "render/Shader.h"
#include "sim/Simulation.h"

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;
constexpr int kW = 320, kH = 180;

// Share of clearly red pixels (the car's paint) in a rectangle given as fractions of the frame.
float redShare(const ImageData& img, float x0, float y0, float x1, float y1) {
    int red = 0, all = 0;
    for (int y = static_cast<int>(y0 * static_cast<float>(img.height)); y < static_cast<int>(y1 * static_cast<float>(img.height)); ++y)
        for (int x = static_cast<int>(x0 * static_cast<float>(img.width)); x < static_cast<int>(x1 * static_cast<float>(img.width)); ++x) {
            const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4];
            red += (p[0] > p[1] + 50 && p[0] > p[2] + 50) ? 1 : 0;
            ++all;
        }
    return all ? static_cast<float>(red) / static_cast<float>(all) : 0.0f;
}

class HeadlessRender : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto c = EglContext::create(kW, kH);
        ASSERT_TRUE(c) << c.error();
        context_ = std::move(*c);
        GameSceneSettings s;
        s.dataDir = kSource;
        s.render.shadowMapSize = 1024;
        auto scene = GameScene::create(s);
        ASSERT_TRUE(scene) << scene.error();
        scene_ = std::move(*scene);
    }
    static void TearDownTestSuite() {
        scene_.reset();
        context_.reset();
    }
    void SetUp() override {
        ASSERT_TRUE(context_ && scene_);
        scene_->setCamera(CameraMode::Chase);
    }

    static CarState carAt(glm::vec3 p, float yaw) {
        CarState c;
        c.position = p;
        c.yawRad = yaw;
        c.orientation = glm::angleAxis(yaw, glm::vec3(0, 1, 0));
        return c;
    }
    static ImageData frame(const CarState& car, const HudData* hud = nullptr) {
        scene_->snapCamera(car);
        scene_->render(car, context_->framebufferSize(), context_->targetFramebuffer(), hud, 1.0f / 60.0f);
        return context_->readPixels();
    }
    static void save(const ImageData& img, const char* name) {
        if (const char* dir = std::getenv("HANDDRIVE_TEST_OUT")) (void)writePng(img, std::filesystem::path(dir) / name);
    }

    static std::unique_ptr<EglContext> context_;
    static std::unique_ptr<GameScene> scene_;
};
std::unique_ptr<EglContext> HeadlessRender::context_;
std::unique_ptr<GameScene> HeadlessRender::scene_;

TEST_F(HeadlessRender, SkyAtTopGroundBelowCarInLowerMiddle) {
    const ImageData img = frame(carAt({0.0f, 0.55f, 0.0f}, 0.0f));
    save(img, "chase.png");
    ASSERT_EQ(img.width, kW);
    const glm::vec3 sky = meanColor(img, 0.0f, 0.0f, 1.0f, 0.15f);
    EXPECT_GT(sky.b, sky.r + 0.1f) << "top of the frame should be blue sky";
    EXPECT_GT(sky.b, 0.5f);
    // Bottom strip: the road or grass, darker than the sky and not blue.
    const glm::vec3 ground = meanColor(img, 0.0f, 0.9f, 1.0f, 1.0f);
    EXPECT_LT(ground.b, sky.b - 0.2f);
    // The red car fills the lower middle: red dominates there, not at the sides.
    const glm::vec3 mid = meanColor(img, 0.4f, 0.5f, 0.6f, 0.8f);
    EXPECT_GT(mid.r, mid.g + 0.15f) << "car body colour expected in the lower middle";
    const glm::vec3 side = meanColor(img, 0.0f, 0.5f, 0.15f, 0.8f);
    EXPECT_LT(side.r - side.g, 0.1f);
}

TEST_F(HeadlessRender, PictureChangesWhenTheCarMoves) {
    // The chase camera follows, so the car stays put on screen while the world slides by: compare
    // two positions with the camera snapped behind each.
    scene_->setCamera(CameraMode::Orbit);
    const CarState a = carAt({0.0f, 0.55f, 0.0f}, 0.0f);
    scene_->snapCamera(a);
    scene_->render(a, context_->framebufferSize(), context_->targetFramebuffer(), nullptr, 0.0f);
    const ImageData first = context_->readPixels();
    CarState b = a;
    b.position.x += 3.0f;  // orbit target follows, but the car model moves relative to its shadow/world
    b.yawRad = 0.8f;
    b.orientation = glm::angleAxis(b.yawRad, glm::vec3(0, 1, 0));
    scene_->render(b, context_->framebufferSize(), context_->targetFramebuffer(), nullptr, 0.0f);
    const ImageData second = context_->readPixels();
    EXPECT_GT(meanAbsDifference(first, second), 0.01f);
    // And the same state renders the same picture (no hidden frame-to-frame state in the renderer).
    scene_->render(b, context_->framebufferSize(), context_->targetFramebuffer(), nullptr, 0.0f);
    EXPECT_LT(meanAbsDifference(second, context_->readPixels()), 1e-4f);
}

TEST_F(HeadlessRender, HudIsDrawnInTheCorners) {
    const CarState car = carAt({0.0f, 0.55f, 0.0f}, 0.0f);
    const ImageData bare = frame(car);
    HudData hud;
    hud.speedKmh = 88.0f;
    hud.zone = PedalZone::Brake;
    hud.checkpointCount = 3;
    hud.checkpoint = 1;
    const ImageData withHud = frame(car, &hud);
    save(withHud, "hud.png");
    // Bottom-left holds the pedal zones, bottom-right the speedometer, top-left the lap panel.
    const ImageData* imgs[2] = {&bare, &withHud};
    auto region = [&](int i, float x0, float y0, float x1, float y1) { return meanColor(*imgs[i], x0, y0, x1, y1); };
    EXPECT_GT(glm::length(region(0, 0.0f, 0.6f, 0.3f, 1.0f) - region(1, 0.0f, 0.6f, 0.3f, 1.0f)), 0.05f);
    EXPECT_GT(glm::length(region(0, 0.7f, 0.6f, 1.0f, 1.0f) - region(1, 0.7f, 0.6f, 1.0f, 1.0f)), 0.05f);
    EXPECT_GT(glm::length(region(0, 0.0f, 0.0f, 0.3f, 0.25f) - region(1, 0.0f, 0.0f, 0.3f, 0.25f)), 0.05f);
    // The pause menu appears in the middle of the frame.
    HudData paused = hud;
    paused.paused = true;
    const ImageData menu = frame(car, &paused);
    EXPECT_GT(glm::length(meanColor(menu, 0.35f, 0.35f, 0.65f, 0.65f) - meanColor(withHud, 0.35f, 0.35f, 0.65f, 0.65f)), 0.05f);
    // The lit zone changes the picture.
    hud.zone = PedalZone::Forward;
    EXPECT_GT(meanAbsDifference(withHud, frame(car, &hud)), 0.0005f);
}

TEST_F(HeadlessRender, CockpitShowsTheSteeringWheelTurning) {
    scene_->setCamera(CameraMode::Cockpit);
    CarState car = carAt({0.0f, 0.55f, 0.0f}, 0.0f);
    const ImageData straight = frame(car);
    save(straight, "cockpit.png");
    car.steerInput = 1.0f;
    const ImageData turned = frame(car);
    // Only the steering wheel differs (a thin rim in the lower middle), so any change is it turning.
    EXPECT_GT(meanAbsDifference(straight, turned), 0.0002f);
    const glm::vec3 sky = meanColor(straight, 0.3f, 0.15f, 0.7f, 0.3f);
    EXPECT_GT(sky.b, sky.r) << "the windscreen looks out at the sky";
}

TEST_F(HeadlessRender, DebugLinesAreDrawnOnceThenCleared) {
    const CarState car = carAt({0.0f, 0.55f, 0.0f}, 0.0f);
    const ImageData bare = frame(car);
    // A magenta cross above the car, where the chase camera looks.
    scene_->debugLines().line({-2.0f, 1.6f, 2.0f}, {2.0f, 1.6f, 2.0f}, {1.0f, 0.0f, 1.0f});
    scene_->debugLines().line({0.0f, 0.6f, 2.0f}, {0.0f, 2.6f, 2.0f}, {1.0f, 0.0f, 1.0f});
    scene_->debugLines().line({0.0f, NAN, 0.0f}, {1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f});  // dropped, no crash
    const ImageData lined = frame(car);
    EXPECT_GT(meanAbsDifference(bare, lined), 0.0005f);
    EXPECT_TRUE(scene_->debugLines().empty());
    EXPECT_LT(meanAbsDifference(bare, frame(car)), 1e-4f);
}

TEST(HeadlessScaled, SceneAtReducedResolutionStillFillsTheFrame) {
    auto c = EglContext::create(kW, kH);
    ASSERT_TRUE(c) << c.error();
    GameSceneSettings s;
    s.dataDir = kSource;
    s.render.msaaSamples = 0;
    s.render.renderScale = 0.5f;
    s.hud = false;
    auto scene = GameScene::create(s);
    ASSERT_TRUE(scene) << scene.error();
    EXPECT_FLOAT_EQ((*scene)->renderer().renderScale(), 0.5f);
    CarState car;
    car.position = {0.0f, 0.55f, 0.0f};
    (*scene)->snapCamera(car);
    (*scene)->render(car, (*c)->framebufferSize(), (*c)->targetFramebuffer(), nullptr, 0.0f);
    const ImageData img = (*c)->readPixels();
    const glm::vec3 sky = meanColor(img, 0.0f, 0.0f, 1.0f, 0.15f);
    EXPECT_GT(sky.b, sky.r + 0.1f);
    EXPECT_GT(redShare(img, 0.35f, 0.45f, 0.65f, 0.9f), 0.08f);  // upscaled to the full frame, car in place
    EXPECT_LT(redShare(img, 0.0f, 0.0f, 0.3f, 0.4f), 0.01f);
}

TEST_F(HeadlessRender, BrokenShaderNamesFileAndLine) {
    auto s = Shader::fromSource("ok.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", "broken.frag",
                                "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(undeclared); }\n");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("broken.frag:3:"), std::string::npos) << s.error();
    EXPECT_EQ(s.error().find('\n'), std::string::npos) << s.error();
}

TEST_F(HeadlessRender, MissingShaderDirectoryIsOneLine) {
    auto r = Renderer::create(kSource / "no-such-dir");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("shader file not found"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("scene.vert"), std::string::npos) << r.error();
}

// The default game scene: the committed circuit model and the real simulation.
TEST_F(HeadlessRender, OnTheCircuitRoadUnderTheCarAndTheViewMovesWithIt) {
    GameSceneSettings s;
    s.dataDir = kSource;
    s.trackModel = kSource / "assets/models/track_default.glb";
    s.render.shadowMapSize = 1024;
    auto scene = GameScene::create(s);
    ASSERT_TRUE(scene) << scene.error();
    auto track = Track::load(trackPath(kSource, "default"));
    ASSERT_TRUE(track) << track.error();
    Simulation sim(std::make_shared<const Track>(std::move(*track)));
    (*scene)->snapCamera(sim.car());
    auto shoot = [&] {
        (*scene)->render(sim.car(), context_->framebufferSize(), context_->targetFramebuffer(), nullptr, 0.0f);
        return context_->readPixels();
    };
    const ImageData start = shoot();
    save(start, "circuit_start.png");
    const glm::vec3 sky = meanColor(start, 0.0f, 0.0f, 1.0f, 0.12f);
    EXPECT_GT(sky.b, sky.r + 0.1f);
    // Just below the car: grey asphalt (channels close together, darker than the sky, not grass green).
    const glm::vec3 road = meanColor(start, 0.42f, 0.9f, 0.58f, 1.0f);
    EXPECT_LT(std::fabs(road.r - road.g), 0.06f) << "road colour " << road.r << " " << road.g << " " << road.b;
    EXPECT_LT(std::fabs(road.g - road.b), 0.06f);
    EXPECT_LT(road.g, sky.g - 0.2f);
    const glm::vec3 car = meanColor(start, 0.44f, 0.55f, 0.56f, 0.75f);
    EXPECT_GT(car.r, car.g + 0.15f) << "the red car sits in the lower middle";
    // Full throttle for 3 s: the car moves on, the camera follows, the picture changes.
    Controls go;
    go.throttle = 1.0f;
    const glm::vec3 p0 = sim.car().position;
    for (int i = 0; i < static_cast<int>(3.0 / sim.dt()); ++i) {
        sim.step(go);
        (*scene)->updateCamera(static_cast<float>(sim.dt()), sim.car());
    }
    EXPECT_GT(glm::length(sim.car().position - p0), 5.0f);
    const ImageData moved = shoot();
    save(moved, "circuit_moved.png");
    EXPECT_GT(meanAbsDifference(start, moved), 0.01f);
    // The chase camera keeps the car in the lower middle; almost nothing red elsewhere.
    EXPECT_GT(redShare(moved, 0.35f, 0.4f, 0.65f, 0.85f), 0.08f);
    EXPECT_LT(redShare(moved, 0.0f, 0.0f, 0.3f, 0.4f), 0.01f);
}

TEST(HeadlessContext, RejectsSillySizes) {
    auto c = EglContext::create(0, 100);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().find("out of range"), std::string::npos);
}

}  // namespace
}  // namespace hd
