#pragma once
// GlContext: the one interface the renderer needs from "something that holds an OpenGL 3.3 core
// context": a GLFW window (platform/GlfwWindow.h) or a headless EGL surfaceless context with an offscreen
// framebuffer (EglContext.h). Both load GL through libepoxy, so the renderer does not care which.

#include <cstdint>

#include <glm/vec2.hpp>

namespace hd {

class GlContext {
public:
    virtual ~GlContext() = default;
    /// Size of the framebuffer frames end up in, pixels.
    virtual glm::ivec2 framebufferSize() const = 0;
    /// GL name of that framebuffer (0 = the window's default framebuffer).
    virtual std::uint32_t targetFramebuffer() const = 0;
    /// Shows the finished frame (swap buffers); nothing for headless contexts.
    virtual void present() = 0;
    /// True when there is no display at all.
    virtual bool isHeadless() const = 0;
};

}  // namespace hd
