#include "render/GameScene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/GltfLoader.h"
#include "render/MeshBuilder.h"

namespace hd {

ModelData flatGroundModel(float radius) {
    ModelData g;
    const int grass = addMaterial(g, "grass", {0.16f, 0.3f, 0.09f, 1.0f}, 0.0f, 0.95f);
    const int asphalt = addMaterial(g, "asphalt", {0.11f, 0.11f, 0.12f, 1.0f}, 0.0f, 0.9f);
    Mesh mesh;
    MeshPrimitive p, road;
    p.material = grass;
    road.material = asphalt;
    const glm::mat4 flat = glm::rotate(glm::mat4(1.0f), 1.5708f, glm::vec3(0, 0, 1));
    addLathe(p, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.01f, 0.0f)) * flat, {{0.0f, radius}, {0.0f, 0.0f}}, 64);
    addBox(road, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.005f, 0.0f)), {6.0f, 0.005f, radius * 0.9f});
    mesh.primitives = {std::move(p), std::move(road)};
    g.meshes.push_back(std::move(mesh));
    addNode(g, "ground", -1, glm::vec3(0.0f), 0);
    return g;
}

std::expected<std::unique_ptr<GameScene>, std::string> GameScene::create(const GameSceneSettings& s) {
    std::unique_ptr<GameScene> scene(new GameScene());
    auto renderer = Renderer::create(s.dataDir / "shaders", s.render);
    if (!renderer) return std::unexpected(renderer.error());
    scene->renderer_ = std::move(*renderer);

    const auto carPath = s.carModel.empty() ? s.dataDir / "assets/models/car.glb" : s.carModel;
    auto carData = loadGltf(carPath);
    if (!carData) return std::unexpected(carData.error());
    scene->warnings_ = carData->warnings;
    auto car = GpuModel::upload(*carData);
    if (!car) return std::unexpected(car.error());
    scene->car_ = std::move(*car);
    if (glm::vec3 lo, hi; carData->bounds(lo, hi)) scene->groundBelowOriginM_ = std::max(0.0f, -lo.y);
    scene->poser_ = std::make_unique<CarPoser>(*scene->car_);
    // The peer car: the same model with its body repainted (a second upload, about 1 MB).
    ModelData peerData = *carData;
    for (Material& m : peerData.materials)
        if (m.name == "paint") m.baseColor = kPeerPaint;
    auto peer = GpuModel::upload(peerData);
    if (!peer) return std::unexpected(peer.error());
    scene->peerCar_ = std::move(*peer);
    scene->peerPoser_ = std::make_unique<CarPoser>(*scene->peerCar_);
    if (!scene->poser_->complete())
        scene->warnings_.push_back(carPath.string() + ": no wheel_fl/fr/rl/rr or steering_wheel nodes; they will not move");

    ModelData worldData;
    if (s.trackData) {
        worldData = *s.trackData;
    } else if (!s.trackModel.empty()) {
        auto w = loadGltf(s.trackModel);
        if (!w) return std::unexpected(w.error());
        scene->warnings_.insert(scene->warnings_.end(), w->warnings.begin(), w->warnings.end());
        worldData = std::move(*w);
    } else {
        worldData = flatGroundModel(600.0f);
    }
    auto world = GpuModel::upload(worldData);
    if (!world) return std::unexpected(world.error());
    scene->world_ = std::move(*world);

    auto pip = PictureInPicture::create(s.dataDir / "shaders");
    if (!pip) return std::unexpected(pip.error());
    scene->pip_ = std::move(*pip);
    auto avatar = VirtualPerson::create();
    if (!avatar) return std::unexpected(avatar.error());
    scene->avatar_ = std::move(*avatar);

    if (s.hud) {
        auto hud = Hud::create(s.window);
        if (!hud) return std::unexpected(hud.error());
        scene->hud_ = std::move(*hud);
    }
    return scene;
}

GameScene::~GameScene() = default;

void GameScene::snapCamera(const CarState& car) {
    chase_.snap(car.position, car.yawRad);
    orbit_.target = car.position;
}

void GameScene::updateCamera(float dtS, const CarState& car) {
    chase_.update(dtS, car.position, car.yawRad, car.velocity);
    orbit_.target = car.position;
    orbit_.distanceM = 9.0f;
    orbit_.pitchRad = 0.35f;
    if (std::isfinite(dtS)) orbit_.yawRad += 0.35f * std::clamp(dtS, 0.0f, 0.5f);
}

CameraView GameScene::currentView(const CarState& car) const {
    switch (mode_) {
        case CameraMode::Cockpit: return cockpitView(car);
        case CameraMode::Orbit: return orbit_.view();
        case CameraMode::Chase: break;
    }
    return chase_.view();
}

glm::mat4 GameScene::avatarRoot(const CarState& car, const CameraView& view) const {
    const VirtualPersonSettings& s = avatar_->settings();
    return hd::avatarRoot(car.position, car.yawRad, mode_ == CameraMode::Cockpit ? s.aheadOfCockpitM : s.besideCarM,
                          groundBelowOriginM_, view.eye);
}

HudAction GameScene::render(const CarState& car, glm::ivec2 size, std::uint32_t target, const HudData* hud, float dtS,
                            const SceneOverlays* overlays) {
    poser_->pose(car, locals_);
    const CameraView view = currentView(car);
    items_.clear();
    items_.push_back({car_.get(), poser_->root(car), &locals_, true});
    items_.push_back({world_.get(), glm::mat4(1.0f), nullptr, true});
    if (overlays && overlays->peerCar) {
        peerPoser_->pose(*overlays->peerCar, peerLocals_);
        items_.push_back({peerCar_.get(), peerPoser_->root(*overlays->peerCar), &peerLocals_, true});
    }
    if (overlays && overlays->avatar) avatar_->appendItems(*overlays->avatar, avatarRoot(car, view), items_);
    renderer_->render(view, items_, size, target, car.position);
    if (!debug_.empty()) {
        renderer_->renderLines(view, debug_, size, target);
        debug_.clear();
    }
    // Under the HUD, so that a pause menu stays on top; below its top-right panel when it is shown.
    if (overlays && overlays->pip)
        pip_->draw(*overlays->pip, size, target, hud && hud_ ? hudTopRightPanelBottomPx(size) : 0.0f);
    if (hud && hud_) return hud_->draw(*hud, size, dtS);
    return HudAction::None;
}

}  // namespace hd
