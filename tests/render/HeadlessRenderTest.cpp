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

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;
constexpr int kW = 320, kH = 180;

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

TEST(HeadlessContext, RejectsSillySizes) {
    auto c = EglContext::create(0, 100);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().find("out of range"), std::string::npos);
}

}  // namespace
}  // namespace hd
