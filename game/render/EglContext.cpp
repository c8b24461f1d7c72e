#include "render/EglContext.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

namespace hd {

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// Tries, in order: Mesa's surfaceless platform (no display, llvmpipe or a render node), an EGL device
// (NVIDIA's driver has no surfaceless platform), and finally the default display.
EGLDisplay openDisplay(std::string& tried) {
    const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint maj = 0, min = 0;
        if (d != EGL_NO_DISPLAY && eglInitialize(d, &maj, &min)) return d;
        tried += "surfaceless ";
    }
    if (hasExtension(clientExt, "EGL_EXT_platform_device") && hasExtension(clientExt, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count))
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                EGLint maj = 0, min = 0;
                if (d != EGL_NO_DISPLAY && eglInitialize(d, &maj, &min)) return d;
            }
        tried += "device ";
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint maj = 0, min = 0;
    if (d != EGL_NO_DISPLAY && eglInitialize(d, &maj, &min)) return d;
    tried += "default";
    return EGL_NO_DISPLAY;
}

}  // namespace

std::expected<std::unique_ptr<EglContext>, std::string> EglContext::create(int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        return std::unexpected("headless: frame size " + std::to_string(width) + "x" + std::to_string(height) +
                               " is out of range (expected 1..16384 per side)");
    if (!epoxy_has_egl())
        return std::unexpected("headless: libEGL could not be loaded (install libegl1 and libegl-mesa0)");
    std::unique_ptr<EglContext> self(new EglContext());
    std::string tried;
    EGLDisplay display = openDisplay(tried);
    if (display == EGL_NO_DISPLAY)
        return std::unexpected("headless: no EGL display could be initialised (tried: " + tried + "); install libegl-mesa0");
    self->display_ = display;
    if (!eglBindAPI(EGL_OPENGL_API)) return std::unexpected("headless: EGL has no desktop OpenGL API");

    EGLConfig config = nullptr;
    const bool noConfig = hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!noConfig) {
        const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(display, attrs, &config, 1, &n) || n < 1)
            return std::unexpected("headless: EGL offers no OpenGL config");
    }
    const EGLint ctxAttrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(display, noConfig ? EGL_NO_CONFIG_KHR : config, EGL_NO_CONTEXT, ctxAttrs);
    if (ctx == EGL_NO_CONTEXT)
        return std::unexpected("headless: EGL could not create an OpenGL 3.3 core context (error 0x" +
                               [] { char b[16]; std::snprintf(b, sizeof b, "%x", eglGetError()); return std::string(b); }() + ")");
    self->context_ = ctx;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        return std::unexpected("headless: eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context missing?)");

    self->size_ = {width, height};
    glGenFramebuffers(1, &self->fbo_);
    glGenRenderbuffers(1, &self->color_);
    glGenRenderbuffers(1, &self->depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, self->color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, self->depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, self->fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, self->color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, self->depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return std::unexpected("headless: the offscreen framebuffer is incomplete");
    glViewport(0, 0, width, height);
    return self;
}

EglContext::~EglContext() {
    if (context_) {
        if (fbo_) glDeleteFramebuffers(1, &fbo_);
        if (color_) glDeleteRenderbuffers(1, &color_);
        if (depth_) glDeleteRenderbuffers(1, &depth_);
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    // The display is left initialised: Mesa shares it per process and a later context reuses it.
}

void EglContext::readPixels(ImageData& out) const {
    const auto w = static_cast<std::size_t>(size_.x), h = static_cast<std::size_t>(size_.y);
    out.width = size_.x;
    out.height = size_.y;
    out.rgba.resize(w * h * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    // GL's rows start at the bottom; images start at the top.
    std::vector<std::uint8_t> row(w * 4);
    for (std::size_t y = 0; y < h / 2; ++y) {
        std::uint8_t* a = &out.rgba[y * w * 4];
        std::uint8_t* b = &out.rgba[(h - 1 - y) * w * 4];
        std::memcpy(row.data(), a, w * 4);
        std::memcpy(a, b, w * 4);
        std::memcpy(b, row.data(), w * 4);
    }
}

ImageData EglContext::readPixels() const {
    ImageData out;
    readPixels(out);
    return out;
}

std::string EglContext::rendererName() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "unknown";
}

}  // namespace hd
