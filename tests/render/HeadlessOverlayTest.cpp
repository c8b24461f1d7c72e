// Headless checks of the tracking views (issue 8): the camera picture-in-picture lands in the top-right
// corner and nowhere else, the right way up and in the right colours; the virtual person stands in
// view and mirrors a raised hand on the screen side it was raised on.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <vector>

#include "render/EglContext.h"
#include "render/GameScene.h"
#include "render/ImageIo.h"
#include "render/PictureInPicture.h"
#include "render/VirtualPerson.h"

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;
constexpr int kW = 480, kH = 270;

const std::uint8_t* px(const ImageData& img, int x, int y) {
    return &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) *
                     4];
}
bool isOrange(const std::uint8_t* p) { return p[0] > 200 && p[1] > 95 && p[1] < 165 && p[2] < 70; }
bool isGreen(const std::uint8_t* p) { return p[1] > 200 && p[0] < 60 && p[2] < 60; }

/// A 160 x 120 BGR test card: orange, with a green block in its top-left corner (40 x 30 pixels).
std::vector<std::uint8_t> testCard() {
    std::vector<std::uint8_t> bgr(160 * 120 * 3);
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 160; ++x) {
            std::uint8_t* p = &bgr[static_cast<std::size_t>(y * 160 + x) * 3];
            const bool marker = x < 40 && y < 30;
            p[0] = 0;                                               // blue
            p[1] = marker ? std::uint8_t{255} : std::uint8_t{128};  // green
            p[2] = marker ? std::uint8_t{0} : std::uint8_t{255};    // red
        }
    return bgr;
}

/// Screen position (pixels, y down) of world point `p` seen from `view` in a `size` frame.
glm::vec2 project(const CameraView& view, glm::vec3 p, glm::ivec2 size) {
    const glm::vec4 c =
        view.projection(static_cast<float>(size.x) / static_cast<float>(size.y)) * view.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(size.x), (0.5f - ndc.y * 0.5f) * static_cast<float>(size.y)};
}

class HeadlessOverlay : public ::testing::Test {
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
    static CarState car() {
        CarState c;
        c.position = {0.0f, 0.55f, 0.0f};
        c.orientation = glm::angleAxis(0.0f, glm::vec3(0, 1, 0));
        return c;
    }
    static ImageData frame(const SceneOverlays* overlays, const HudData* hud = nullptr) {
        scene_->snapCamera(car());
        scene_->render(car(), context_->framebufferSize(), context_->targetFramebuffer(), hud, 1.0f / 60.0f, overlays);
        return context_->readPixels();
    }
    static void save(const ImageData& img, const char* name) {
        if (const char* dir = std::getenv("HANDDRIVE_TEST_OUT")) (void)writePng(img, std::filesystem::path(dir) / name);
    }
    static std::unique_ptr<EglContext> context_;
    static std::unique_ptr<GameScene> scene_;
};
std::unique_ptr<EglContext> HeadlessOverlay::context_;
std::unique_ptr<GameScene> HeadlessOverlay::scene_;

TEST_F(HeadlessOverlay, PictureInPictureFillsTheTopRightCornerOnly) {
    const std::vector<std::uint8_t> card = testCard();
    const ImageView view{160, 120, card.data(), PixelOrder::Bgr, 7};
    const SceneOverlays overlays{&view, nullptr};
    const ImageData img = frame(&overlays);
    save(img, "overlay_pip.png");
    const PixelRect r = pictureInPictureRect({kW, kH}, 160, 120);
    ASSERT_FALSE(r.empty());
    EXPECT_GT(r.x, kW / 2) << "right half";
    EXPECT_LT(r.y + r.height, kH / 2 + 20) << "top";
    // Inside: orange everywhere but the top-left block, which is green (not flipped, BGR read as BGR).
    int orangeIn = 0, allIn = 0, greenCorner = 0, allCorner = 0, orangeOut = 0, allOut = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const bool in = x >= r.x + 1 && x < r.x + r.width - 1 && y >= r.y + 1 && y < r.y + r.height - 1;
            const bool onEdge = x >= r.x - 3 && x < r.x + r.width + 3 && y >= r.y - 3 && y < r.y + r.height + 3;
            const float u = static_cast<float>(x - r.x) / static_cast<float>(r.width);
            const float v = static_cast<float>(y - r.y) / static_cast<float>(r.height);
            if (in && u < 0.2f && v < 0.2f) {
                greenCorner += isGreen(px(img, x, y)) ? 1 : 0;
                ++allCorner;
            } else if (in && (u > 0.3f || v > 0.3f)) {
                orangeIn += isOrange(px(img, x, y)) ? 1 : 0;
                ++allIn;
            } else if (!onEdge) {
                orangeOut += isOrange(px(img, x, y)) ? 1 : 0;
                ++allOut;
            }
        }
    EXPECT_GT(static_cast<float>(orangeIn) / static_cast<float>(allIn), 0.98f);
    EXPECT_GT(static_cast<float>(greenCorner) / static_cast<float>(allCorner), 0.95f);
    EXPECT_LT(static_cast<float>(orangeOut) / static_cast<float>(allOut), 0.002f)
        << "the picture leaks outside its corner";
    // Thin light border just outside the picture.
    const std::uint8_t* border = px(img, r.x - 1, r.y + r.height / 2);
    EXPECT_GT(border[0], 200);
    EXPECT_GT(border[1], 200);
    EXPECT_GT(border[2], 200);
    // Without overlays the corner shows the scene again.
    const ImageData bare = frame(nullptr);
    EXPECT_FALSE(isOrange(px(bare, r.x + r.width / 2, r.y + r.height / 2)));
}

TEST_F(HeadlessOverlay, PictureInPictureSitsBelowTheHudPanelAndOnTheHudFrame) {
    const std::vector<std::uint8_t> card = testCard();
    const ImageView view{160, 120, card.data(), PixelOrder::Bgr, 8};
    const SceneOverlays overlays{&view, nullptr};
    HudData hud;
    const ImageData img = frame(&overlays, &hud);
    const PixelRect r = pictureInPictureRect({kW, kH}, 160, 120, hudTopRightPanelBottomPx({kW, kH}));
    EXPECT_GT(r.y, pictureInPictureRect({kW, kH}, 160, 120).y);
    EXPECT_TRUE(isOrange(px(img, r.x + r.width * 3 / 4, r.y + r.height * 3 / 4)));
    EXPECT_TRUE(isGreen(px(img, r.x + r.width / 10, r.y + r.height / 10)));
}

TEST_F(HeadlessOverlay, PictureIsUploadedOncePerSerial) {
    auto pip = PictureInPicture::create(kSource / "shaders");
    ASSERT_TRUE(pip) << pip.error();
    std::vector<std::uint8_t> card = testCard();
    ImageView view{160, 120, card.data(), PixelOrder::Bgr, 1};
    (*pip)->draw(view, context_->framebufferSize(), context_->targetFramebuffer());
    (*pip)->draw(view, context_->framebufferSize(), context_->targetFramebuffer());
    EXPECT_EQ((*pip)->uploads(), 1);
    view.serial = 2;
    const PixelRect r = (*pip)->draw(view, context_->framebufferSize(), context_->targetFramebuffer());
    EXPECT_EQ((*pip)->uploads(), 2);
    // RGB order: the orange bytes (0, 128, 255) now read as blue-ish.
    view.order = PixelOrder::Rgb;
    view.serial = 3;
    (*pip)->draw(view, context_->framebufferSize(), context_->targetFramebuffer());
    const ImageData img = context_->readPixels();
    const std::uint8_t* p = px(img, r.x + r.width * 3 / 4, r.y + r.height * 3 / 4);
    EXPECT_LT(p[0], 30);
    EXPECT_GT(p[2], 230);
    const ImageView broken{0, 120, card.data(), PixelOrder::Bgr, 4};
    EXPECT_TRUE((*pip)->draw(broken, context_->framebufferSize(), context_->targetFramebuffer()).empty());
}

TEST_F(HeadlessOverlay, VirtualPersonMirrorsARaisedHandOnItsScreenSide) {
    AvatarPose lowered;
    lowered.right = {-3.0f, 3.5f, true, false};  // unmirrored camera: right hand on the image's left
    lowered.left = {3.0f, 3.5f, true, false};
    AvatarPose raised = lowered;
    raised.left = {3.5f, -4.0f, true, false};  // the hand on the image's right goes up above the face
    SceneOverlays with{nullptr, &lowered};
    const ImageData bare = frame(nullptr);
    const ImageData down = frame(&with);
    with.avatar = &raised;
    const ImageData up = frame(&with);
    save(down, "overlay_avatar_down.png");
    save(up, "overlay_avatar_up.png");

    const CameraView view = scene_->currentView(car());
    const glm::mat4 root = scene_->avatarRoot(car(), view);
    const AvatarSkeleton k = avatarSkeleton(raised);
    const glm::vec2 head = project(view, glm::vec3(root * glm::vec4(k.head, 1.0f)), {kW, kH});
    const glm::vec2 hand = project(view, glm::vec3(root * glm::vec4(k.left.hand, 1.0f)), {kW, kH});
    // The figure stands in view, right of the car (the frame's middle).
    EXPECT_GT(head.x, 0.55f * kW);
    EXPECT_LT(head.x, 0.95f * kW);
    EXPECT_GT(head.y, 0.05f * kH);
    EXPECT_LT(head.y, 0.9f * kH);
    auto around = [&](const ImageData& img, glm::vec2 c, float half) {
        return meanColor(img, (c.x - half) / kW, (c.y - half) / kH, (c.x + half) / kW, (c.y + half) / kH);
    };
    EXPECT_GT(glm::length(around(bare, head, 2.0f) - around(down, head, 2.0f)), 0.1f)
        << "the head is drawn where the skeleton says";
    EXPECT_GT(hand.x, head.x) << "the raised hand is on the screen's right of the head";
    EXPECT_LT(hand.y, head.y) << "and above it";

    // Where the two frames differ: around the raised hand (and the arm below it), right of the head.
    double sx = 0.0, sy = 0.0;
    int changed = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const std::uint8_t *a = px(down, x, y), *b = px(up, x, y);
            if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 60) {
                sx += x;
                sy += y;
                ++changed;
            }
        }
    ASSERT_GT(changed, 20) << "raising a hand changes the picture";
    const float cx = static_cast<float>(sx / changed), cy = static_cast<float>(sy / changed);
    EXPECT_GT(cx, head.x) << "the change is on the screen's right of the head";
    const float pxPerMetre =
        std::abs(project(view, glm::vec3(root * glm::vec4(k.head + glm::vec3(0, 1, 0), 1.0f)), {kW, kH}).y - head.y);
    EXPECT_LT(std::abs(cx - head.x), 1.0f * pxPerMetre) << "and near the figure";
    EXPECT_LT(std::abs(cy - head.y), 1.0f * pxPerMetre);
    // The raised hand's own pixels are the left hand's colour (blue); at the mirror spot left of the
    // head nothing changed.
    const glm::vec3 atHand = around(up, hand, 2.0f);
    EXPECT_GT(atHand.b, atHand.r + 0.2f) << "left hand drawn blue where it was raised";
    const glm::vec2 mirrorSpot(2.0f * head.x - hand.x, hand.y);
    EXPECT_LT(glm::length(around(down, mirrorSpot, 3.0f) - around(up, mirrorSpot, 3.0f)), 0.02f)
        << "nothing rose on the other side";
}

TEST_F(HeadlessOverlay, VirtualPersonIsInViewFromTheCockpit) {
    scene_->setCamera(CameraMode::Cockpit);
    AvatarPose pose;
    pose.right = {-3.0f, 3.5f, true, true};
    pose.left = {3.0f, 3.5f, false, false};
    const SceneOverlays with{nullptr, &pose};
    const ImageData bare = frame(nullptr);
    const ImageData img = frame(&with);
    save(img, "overlay_avatar_cockpit.png");
    const CameraView view = scene_->currentView(car());
    const glm::mat4 root = scene_->avatarRoot(car(), view);
    const glm::vec2 head = project(view, glm::vec3(root * glm::vec4(avatarSkeleton(pose).head, 1.0f)), {kW, kH});
    const glm::vec2 chest = project(view, glm::vec3(root * glm::vec4(0.0f, 1.2f, 0.0f, 1.0f)), {kW, kH});
    EXPECT_GT(head.x, 0.5f * kW) << "ahead on the right";
    EXPECT_LT(head.x, kW);
    EXPECT_GT(head.y, 0.0f);
    EXPECT_LT(head.y, kH);
    // Seen through the windscreen: the chest is drawn where projected (the yellow shirt).
    const glm::vec3 a = meanColor(bare, (chest.x - 1) / kW, (chest.y - 1) / kH, (chest.x + 1) / kW, (chest.y + 1) / kH);
    const glm::vec3 b = meanColor(img, (chest.x - 1) / kW, (chest.y - 1) / kH, (chest.x + 1) / kW, (chest.y + 1) / kH);
    EXPECT_GT(glm::length(a - b), 0.1f);
}

}  // namespace
}  // namespace hd
