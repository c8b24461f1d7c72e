#pragma once
// GameScene: the driving scene as the player sees it — car model posed from a CarState, the circuit
// model (or a plain ground when there is none), the active camera rig, the HUD and, on request, the
// tracking checks (SceneOverlays: the camera picture-in-picture and the virtual person). One object used by
// the window game, headless drives, tests and the frame-time benchmark, so they all see the same frame.

#include <expected>
#include <filesystem>
#include <memory>
#include <string>

#include "render/Camera.h"
#include "render/CarPose.h"
#include "render/GpuModel.h"
#include "render/Hud.h"
#include "render/PictureInPicture.h"
#include "render/Renderer.h"
#include "render/SceneOverlays.h"
#include "render/VirtualPerson.h"

struct GLFWwindow;

namespace hd {

/// Linear RGBA of the peer car's body ("paint" material), told apart from the player's red at a glance.
inline constexpr glm::vec4 kPeerPaint{0.03f, 0.22f, 0.75f, 1.0f};

struct GameSceneSettings {
    std::filesystem::path dataDir;        ///< holds shaders/ and assets/
    std::filesystem::path carModel;       ///< default: <dataDir>/assets/models/car.glb
    std::filesystem::path trackModel;     ///< empty = flat ground plane (unless trackData is set)
    const ModelData* trackData = nullptr; ///< world built in memory; wins over trackModel
    RenderSettings render;
    bool hud = true;
    GLFWwindow* window = nullptr;         ///< for HUD input; null when headless
};

class GameScene {
public:
    static std::expected<std::unique_ptr<GameScene>, std::string> create(const GameSceneSettings& settings);
    ~GameScene();

    CameraMode camera() const { return mode_; }
    void setCamera(CameraMode mode) { mode_ = mode; }
    void cycleCamera() { mode_ = nextCameraMode(mode_); }
    /// Puts the chase camera at rest behind the car (start, reset).
    void snapCamera(const CarState& car);
    /// Advances the camera rigs by dtS (render time) following `car` (already interpolated).
    void updateCamera(float dtS, const CarState& car);
    /// Draws car + world + (optionally) HUD into framebuffer `target` of `size` pixels, and the
    /// `overlays` that are set (null = none): the virtual person in the scene, the camera picture in
    /// the top-right corner below the HUD's FPS panel. Returns the HUD's pause-menu action.
    HudAction render(const CarState& car, glm::ivec2 size, std::uint32_t target, const HudData* hud, float dtS,
                     const SceneOverlays* overlays = nullptr);
    /// Figure-to-world transform of the virtual person for `car` seen from `view` (beside the car on
    /// its right for the chase and orbit cameras, ahead on the right in the cockpit).
    glm::mat4 avatarRoot(const CarState& car, const CameraView& view) const;

    CameraView currentView(const CarState& car) const;
    /// Lines to draw over the next frame (fill with Simulation::drawDebug); cleared after each render.
    DebugLines& debugLines() { return debug_; }
    Renderer& renderer() { return *renderer_; }
    /// Warnings from loading the models (unsupported optional features), one line each.
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    GameScene() = default;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<GpuModel> car_, world_;
    std::unique_ptr<CarPoser> poser_;
    std::unique_ptr<GpuModel> peerCar_;       ///< the car model repainted kPeerPaint
    std::unique_ptr<CarPoser> peerPoser_;
    std::vector<glm::mat4> peerLocals_;
    std::unique_ptr<Hud> hud_;
    std::unique_ptr<PictureInPicture> pip_;
    std::unique_ptr<VirtualPerson> avatar_;
    float groundBelowOriginM_ = 0.0f;  ///< car origin above the bottom of its tyres, metres
    std::vector<DrawItem> items_;
    ChaseCamera chase_;
    OrbitCamera orbit_;
    CameraMode mode_ = CameraMode::Chase;
    std::vector<glm::mat4> locals_;
    std::vector<std::string> warnings_;
    DebugLines debug_;
};

/// Flat ground: a large grass disc with a grey asphalt pad, for scenes without a track model.
ModelData flatGroundModel(float radiusM);

}  // namespace hd
