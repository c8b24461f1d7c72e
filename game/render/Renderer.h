#pragma once
// Renderer: draws a list of GpuModels under a sun with a shadow map, a sky gradient and distance fog,
// into an offscreen multisampled framebuffer that is resolved into the context's target framebuffer.
// The same code path serves the window and the headless EGL context.

#include <cstdint>
#include <expected>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/GpuModel.h"
#include "render/Shader.h"

namespace hd {

/// Where the eye is and what it sees. World frame (+Y up), metres, radians.
struct CameraView {
    glm::vec3 eye{0.0f, 2.0f, -6.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYRad = 1.0f;   ///< vertical field of view
    float nearM = 0.1f;
    float farM = 2000.0f;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

/// One model instance. `locals` optionally replaces the model's node-local transforms (same count).
struct DrawItem {
    const GpuModel* model = nullptr;
    glm::mat4 transform{1.0f};
    const std::vector<glm::mat4>* locals = nullptr;
    bool castsShadow = true;
};

struct RenderSettings {
    int msaaSamples = 4;          ///< 0/1 = off; clamped to GL_MAX_SAMPLES
    int shadowMapSize = 2048;     ///< texels per side; 0 = no shadows
    float shadowRadiusM = 40.0f;  ///< half size of the shadow box around the focus point
    glm::vec3 sunDirection{0.45f, 0.8f, 0.35f};  ///< towards the sun (normalised on use)
    glm::vec3 sunColor{1.75f, 1.65f, 1.5f};        ///< linear
    glm::vec3 skyAmbient{0.34f, 0.42f, 0.55f};
    glm::vec3 groundAmbient{0.16f, 0.15f, 0.12f};
    glm::vec3 zenith{0.12f, 0.3f, 0.72f};
    glm::vec3 horizon{0.55f, 0.66f, 0.8f};       ///< also the fog colour
    float fogDensity = 0.0018f;                    ///< 1/m
};

class Renderer {
public:
    /// Loads the shaders from `shaderDir` (scene, shadow, sky). One-line error on failure.
    static std::expected<std::unique_ptr<Renderer>, std::string> create(const std::filesystem::path& shaderDir,
                                                                        const RenderSettings& settings = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Renders one frame of `items` seen from `camera` into framebuffer `target` of `size` pixels.
    /// `focus` centres the shadow box (usually the car).
    void render(const CameraView& camera, std::span<const DrawItem> items, glm::ivec2 size, std::uint32_t target,
                glm::vec3 focus);

    const RenderSettings& settings() const { return settings_; }
    RenderSettings& settings() { return settings_; }
    /// MSAA samples actually in use.
    int samples() const { return samples_; }

private:
    Renderer() = default;
    void ensureTargets(glm::ivec2 size);
    void drawItems(Shader& shader, std::span<const DrawItem> items, bool shadowPass, bool blendPass);

    RenderSettings settings_;
    Shader scene_, shadow_, sky_;
    std::uint32_t emptyVao_ = 0;
    std::uint32_t shadowFbo_ = 0, shadowTex_ = 0;
    std::uint32_t msaaFbo_ = 0, msaaColor_ = 0, msaaDepth_ = 0;
    glm::ivec2 msaaSize_{0};
    int samples_ = 0;
    std::uint32_t whiteTex_ = 0;
    std::vector<glm::mat4> scratch_;
};

}  // namespace hd
