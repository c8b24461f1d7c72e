#pragma once
// EglContext: an OpenGL 3.3 core context with no display (EGL, Mesa's surfaceless platform, or an
// EGL device on machines with a GPU), rendering into an RGBA8 framebuffer object that is read back
// with glReadPixels. This is what `--headless`, the tests and the benchmark use.

#include <expected>
#include <memory>
#include <string>

#include "render/GlContext.h"
#include "render/ModelData.h"

namespace hd {

class EglContext final : public GlContext {
public:
    /// Creates the context and a width x height target framebuffer and makes it current.
    /// Fails with one line (no EGL, no surfaceless/device platform, no 3.3 core context).
    static std::expected<std::unique_ptr<EglContext>, std::string> create(int width, int height);
    ~EglContext() override;
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    glm::ivec2 framebufferSize() const override { return size_; }
    std::uint32_t targetFramebuffer() const override { return fbo_; }
    void present() override {}
    bool isHeadless() const override { return true; }

    /// Reads the target framebuffer back as RGBA8, top row first.
    ImageData readPixels() const;
    /// Reads into `out` (resized as needed) without reallocating when the size is unchanged.
    void readPixels(ImageData& out) const;
    /// GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string rendererName() const;

private:
    EglContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    glm::ivec2 size_{0};
    std::uint32_t fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace hd
