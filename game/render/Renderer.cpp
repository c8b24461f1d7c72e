#include "render/Renderer.h"

#include <algorithm>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace hd {

glm::mat4 CameraView::view() const { return glm::lookAt(eye, target, up); }
glm::mat4 CameraView::projection(float aspect) const { return glm::perspective(fovYRad, aspect, nearM, farM); }

std::expected<std::unique_ptr<Renderer>, std::string> Renderer::create(const std::filesystem::path& dir,
                                                                      const RenderSettings& settings) {
    std::unique_ptr<Renderer> r(new Renderer());
    r->settings_ = settings;
    auto scene = Shader::load(dir, "scene");
    if (!scene) return std::unexpected(scene.error());
    auto shadow = Shader::load(dir, "shadow");
    if (!shadow) return std::unexpected(shadow.error());
    auto sky = Shader::load(dir, "sky");
    if (!sky) return std::unexpected(sky.error());
    r->scene_ = std::move(*scene);
    r->shadow_ = std::move(*shadow);
    r->sky_ = std::move(*sky);
    glGenVertexArrays(1, &r->emptyVao_);

    if (settings.shadowMapSize > 0) {
        glGenTextures(1, &r->shadowTex_);
        glBindTexture(GL_TEXTURE_2D, r->shadowTex_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, settings.shadowMapSize, settings.shadowMapSize, 0,
                     GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glGenFramebuffers(1, &r->shadowFbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, r->shadowFbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, r->shadowTex_, 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return std::unexpected("renderer: the shadow-map framebuffer is incomplete");
    }
    const std::uint8_t white[4] = {255, 255, 255, 255};
    glGenTextures(1, &r->whiteTex_);
    glBindTexture(GL_TEXTURE_2D, r->whiteTex_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    r->samples_ = settings.msaaSamples > 1 ? std::min(settings.msaaSamples, static_cast<int>(maxSamples)) : 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return r;
}

Renderer::~Renderer() {
    if (msaaFbo_) glDeleteFramebuffers(1, &msaaFbo_);
    if (msaaColor_) glDeleteRenderbuffers(1, &msaaColor_);
    if (msaaDepth_) glDeleteRenderbuffers(1, &msaaDepth_);
    if (shadowFbo_) glDeleteFramebuffers(1, &shadowFbo_);
    if (shadowTex_) glDeleteTextures(1, &shadowTex_);
    if (whiteTex_) glDeleteTextures(1, &whiteTex_);
    if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

void Renderer::ensureTargets(glm::ivec2 size) {
    if (samples_ < 2 || size == msaaSize_) return;
    if (!msaaFbo_) {
        glGenFramebuffers(1, &msaaFbo_);
        glGenRenderbuffers(1, &msaaColor_);
        glGenRenderbuffers(1, &msaaDepth_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, msaaColor_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, size.x, size.y);
    glBindRenderbuffer(GL_RENDERBUFFER, msaaDepth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, size.x, size.y);
    glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColor_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaaDepth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) samples_ = 0;  // degrade: no MSAA
    msaaSize_ = size;
}

void Renderer::drawItems(Shader& shader, std::span<const DrawItem> items, bool shadowPass, bool blendPass) {
    for (const auto& item : items) {
        if (!item.model || (shadowPass && !item.castsShadow)) continue;
        const GpuModel& m = *item.model;
        m.nodeMatrices(item.transform, item.locals, scratch_);
        for (std::size_t n = 0; n < m.nodes().size(); ++n) {
            const int meshIndex = m.nodes()[n].mesh;
            if (meshIndex < 0 || !m.inScene(static_cast<int>(n))) continue;
            const glm::mat4& model = scratch_[n];
            bool matrixSet = false;
            for (const auto& p : m.meshes()[static_cast<std::size_t>(meshIndex)]) {
                const Material* mat = p.material >= 0 && p.material < static_cast<int>(m.materials().size())
                                          ? &m.materials()[static_cast<std::size_t>(p.material)]
                                          : nullptr;
                const bool blended = mat && mat->blend;
                if (shadowPass ? blended : blended != blendPass) continue;
                if (!matrixSet) {
                    shader.set("uModel", model);
                    if (!shadowPass) shader.set("uNormalMatrix", glm::mat3(glm::inverseTranspose(model)));
                    matrixSet = true;
                }
                if (!shadowPass) {
                    const Material def;
                    const Material& mm = mat ? *mat : def;
                    shader.set("uBaseColor", mat ? mm.baseColor : glm::vec4(0.7f, 0.7f, 0.7f, 1.0f));
                    shader.set("uEmissive", mm.emissive);
                    shader.set("uRoughness", mm.roughness);
                    shader.set("uMetallic", mm.metallic);
                    const std::uint32_t tex = m.texture(mm.baseColorTexture);
                    shader.set("uHasTexture", tex ? 1 : 0);
                    glActiveTexture(GL_TEXTURE0);
                    glBindTexture(GL_TEXTURE_2D, tex ? tex : whiteTex_);
                }
                glBindVertexArray(p.vao);
                glDrawElements(GL_TRIANGLES, p.indexCount, GL_UNSIGNED_INT, nullptr);
            }
        }
    }
    glBindVertexArray(0);
}

void Renderer::render(const CameraView& camera, std::span<const DrawItem> items, glm::ivec2 size, std::uint32_t target,
                      glm::vec3 focus) {
    if (size.x < 1 || size.y < 1) return;
    const glm::vec3 sun = glm::normalize(settings_.sunDirection);

    // --- Shadow pass: an orthographic box around the focus, snapped to shadow texels so the
    // shadow edges do not shimmer as the car moves.
    glm::mat4 lightViewProj(1.0f);
    const bool shadows = shadowFbo_ != 0;
    if (shadows) {
        const float r = settings_.shadowRadiusM;
        const float texel = 2.0f * r / static_cast<float>(settings_.shadowMapSize);
        const glm::vec3 up = std::abs(sun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), -sun, up);
        glm::vec3 f = glm::vec3(lightView * glm::vec4(focus, 1.0f));
        f.x = std::floor(f.x / texel) * texel;
        f.y = std::floor(f.y / texel) * texel;
        const glm::mat4 proj = glm::ortho(f.x - r, f.x + r, f.y - r, f.y + r, -f.z - 3.0f * r, -f.z + 3.0f * r);
        lightViewProj = proj * lightView;
        glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
        glViewport(0, 0, settings_.shadowMapSize, settings_.shadowMapSize);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5f, 3.0f);
        shadow_.use();
        shadow_.set("uLightViewProj", lightViewProj);
        drawItems(shadow_, items, true, false);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    // --- Main pass into the MSAA buffer (or straight into the target without MSAA).
    ensureTargets(size);
    const std::uint32_t fbo = samples_ >= 2 ? msaaFbo_ : target;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, size.x, size.y);
    glDepthMask(GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
    const glm::mat4 view = camera.view();
    const glm::mat4 proj = camera.projection(aspect);
    const glm::mat4 viewProj = proj * view;

    // Sky: no depth writes, drawn first at the far plane.
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    sky_.use();
    sky_.set("uInvViewProj", glm::inverse(proj * glm::mat4(glm::mat3(view))));
    sky_.set("uSunDir", sun);
    sky_.set("uZenith", settings_.zenith);
    sky_.set("uHorizon", settings_.horizon);
    sky_.set("uGround", settings_.groundAmbient * 0.8f);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    scene_.use();
    scene_.set("uViewProj", viewProj);
    scene_.set("uLightViewProj", lightViewProj);
    scene_.set("uCameraPos", camera.eye);
    scene_.set("uSunDir", sun);
    scene_.set("uSunColor", settings_.sunColor);
    scene_.set("uSkyAmbient", settings_.skyAmbient);
    scene_.set("uGroundAmbient", settings_.groundAmbient);
    scene_.set("uFogColor", settings_.horizon);
    scene_.set("uFogDensity", settings_.fogDensity);
    scene_.set("uShadows", shadows ? 1 : 0);
    scene_.set("uBaseTexture", 0);
    scene_.set("uShadowMap", 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, shadowTex_);
    drawItems(scene_, items, false, false);
    // Transparent parts (glass) after everything opaque, without depth writes.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    drawItems(scene_, items, false, true);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glActiveTexture(GL_TEXTURE0);

    if (fbo != target) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
        glBlitFramebuffer(0, 0, size.x, size.y, 0, 0, size.x, size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target);
}

}  // namespace hd
