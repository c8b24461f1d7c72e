#include "app/ViewCommand.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include "platform/GlfwWindow.h"
#include "render/Camera.h"
#include "render/EglContext.h"
#include "render/GltfLoader.h"
#include "render/ImageIo.h"
#include "render/MeshBuilder.h"
#include "render/Renderer.h"

namespace hd {

namespace {

struct ViewOptions {
    std::string model;
    std::string screenshot;
    std::string dataDir = HANDDRIVE_DATA_DIR;
    int width = 1280;
    int height = 720;
    float yawDeg = 35.0f;
    float pitchDeg = 14.0f;
    float distance = 0.0f;  // 0 = fit the model
    bool headless = false;
    int maxFrames = 0;  // window: close after this many frames (automated runs)
};

// A plain ground disc under the model, so the sun's shadow shows where the model stands.
ModelData groundModel(float y, float radius) {
    ModelData g;
    const int mat = addMaterial(g, "ground", {0.2f, 0.22f, 0.19f, 1.0f}, 0.0f, 0.95f);
    Mesh mesh;
    MeshPrimitive p;
    p.material = mat;
    addLathe(p, glm::rotate(glm::mat4(1.0f), 1.5708f, glm::vec3(0, 0, 1)), {{0.0f, radius}, {0.0f, 0.0f}}, 64);
    mesh.primitives.push_back(std::move(p));
    g.meshes.push_back(std::move(mesh));
    addNode(g, "ground", -1, glm::vec3(0.0f, y, 0.0f), 0);
    return g;
}

int runView(const ViewOptions& o) {
    auto data = loadGltf(o.model);
    if (!data) {
        std::fprintf(stderr, "view: %s\n", data.error().c_str());
        return 1;
    }
    for (const auto& w : data->warnings) std::fprintf(stderr, "view: warning: %s\n", w.c_str());
    glm::vec3 lo, hi;
    if (!data->bounds(lo, hi)) {
        lo = glm::vec3(-1.0f);
        hi = glm::vec3(1.0f);
        std::fprintf(stderr, "view: warning: %s has no triangles to show\n", o.model.c_str());
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 0.01f);

    const bool headless = o.headless || !o.screenshot.empty() || !std::getenv("DISPLAY");
    std::unique_ptr<GlContext> context;
    EglContext* egl = nullptr;
    GlfwWindow* window = nullptr;
    if (headless) {
        auto c = EglContext::create(o.width, o.height);
        if (!c) {
            std::fprintf(stderr, "view: %s\n", c.error().c_str());
            return 1;
        }
        egl = c->get();
        context = std::move(*c);
    } else {
        WindowSettings ws;
        ws.width = o.width;
        ws.height = o.height;
        ws.title = "HandDrive view: " + o.model;
        auto c = GlfwWindow::create(ws);
        if (!c) {
            std::fprintf(stderr, "view: %s\n", c.error().c_str());
            return 1;
        }
        window = c->get();
        context = std::move(*c);
    }
    RenderSettings rs;
    rs.shadowRadiusM = std::max(radius * 1.6f, 2.0f);
    rs.renderScale = headless ? 1.0f : -1.0f;  // a window on llvmpipe renders the scene at 0.6 scale
    auto renderer = Renderer::create(std::filesystem::path(o.dataDir) / "shaders", rs);
    if (!renderer) {
        std::fprintf(stderr, "view: %s\n", renderer.error().c_str());
        return 1;
    }
    auto model = GpuModel::upload(*data);
    if (!model) {
        std::fprintf(stderr, "view: %s\n", model.error().c_str());
        return 1;
    }
    auto ground = GpuModel::upload(groundModel(lo.y - 0.002f, radius * 20.0f));
    if (!ground) {
        std::fprintf(stderr, "view: %s\n", ground.error().c_str());
        return 1;
    }
    OrbitCamera orbit;
    orbit.target = centre;
    orbit.yawRad = glm::radians(o.yawDeg);
    orbit.pitchRad = glm::radians(o.pitchDeg);
    orbit.distanceM = o.distance > 0.0f ? o.distance : radius / std::tan(orbit.fovYRad * 0.5f) * 1.1f;
    const DrawItem items[2] = {{model->get(), glm::mat4(1.0f), nullptr, true}, {ground->get(), glm::mat4(1.0f), nullptr, false}};

    if (headless) {
        (*renderer)->render(orbit.view(), items, context->framebufferSize(), context->targetFramebuffer(), centre);
        const ImageData frame = egl->readPixels();
        const std::string out = o.screenshot.empty() ? "view.png" : o.screenshot;
        if (auto r = writePng(frame, out); !r) {
            std::fprintf(stderr, "view: %s\n", r.error().c_str());
            return 1;
        }
        std::printf("view: wrote %s (%dx%d, %zu triangles, renderer %s)\n", out.c_str(), frame.width, frame.height,
                    data->triangleCount(), egl->rendererName().c_str());
        return 0;
    }
    double last = window->timeS();
    double lastX = 0.0, lastY = 0.0;
    bool dragging = false;
    int frames = 0;
    while (!window->shouldClose()) {
        for (GameKey k : window->pollEvents()) {
            if (k == GameKey::Quit) window->requestClose();
            if (k == GameKey::Fullscreen) window->toggleFullscreen();
        }
        const double now = window->timeS();
        const auto dt = static_cast<float>(now - last);
        last = now;
        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window->handle(), &x, &y);
        if (glfwGetMouseButton(window->handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            if (dragging) {
                orbit.yawRad -= static_cast<float>(x - lastX) * 0.008f;
                orbit.pitchRad = std::clamp(orbit.pitchRad + static_cast<float>(y - lastY) * 0.006f, -0.2f, 1.45f);
            }
            dragging = true;
        } else {
            dragging = false;
            orbit.yawRad += dt * 0.25f;  // slow turntable when idle
        }
        lastX = x;
        lastY = y;
        const DriveKeys keys = window->driveKeys();
        if (keys.throttle) orbit.distanceM *= std::exp(-dt);
        if (keys.back) orbit.distanceM *= std::exp(dt);
        (*renderer)->render(orbit.view(), items, context->framebufferSize(), 0, centre);
        context->present();
        if (o.maxFrames > 0 && ++frames >= o.maxFrames) window->requestClose();
    }
    std::printf("view: closed after %d frames\n", frames);
    return 0;
}

}  // namespace

void addViewCommand(CLI::App& app) {
    auto opts = std::make_shared<ViewOptions>();
    CLI::App* cmd = app.add_subcommand("view", "Show a glTF 2.0 model with an orbit camera (window, or headless with --screenshot)");
    cmd->add_option("model", opts->model, "glTF 2.0 file (.gltf or .glb)")->required();
    cmd->add_option("--screenshot", opts->screenshot, "render one frame headless and write it as PNG");
    cmd->add_option("--width", opts->width, "frame width, pixels")->check(CLI::Range(16, 8192));
    cmd->add_option("--height", opts->height, "frame height, pixels")->check(CLI::Range(16, 8192));
    cmd->add_option("--yaw", opts->yawDeg, "orbit angle around the model, degrees");
    cmd->add_option("--pitch", opts->pitchDeg, "orbit elevation, degrees")->check(CLI::Range(-89.0, 89.0));
    cmd->add_option("--distance", opts->distance, "orbit distance, metres (default: fit the model)");
    cmd->add_flag("--headless", opts->headless, "render offscreen through EGL (default when DISPLAY is unset)");
    cmd->add_option("--data-dir", opts->dataDir, "folder holding shaders/ and assets/");
    cmd->add_option("--max-frames", opts->maxFrames, "window: quit after this many frames (automated runs)");
    cmd->callback([opts] {
        const int rc = runView(*opts);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace hd
