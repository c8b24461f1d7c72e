// render_frame_bench: headless frame time of the default driving scene (circuit, car, shadows, MSAA,
// HUD) through EGL, split into simulation (4 ticks of 1/240 s = one 60 Hz frame), rendering (until
// glFinish returns) and readback (glReadPixels + flip). Each configuration is compared with an empty
// frame (clear + resolve + readback) measured in the same run, so numbers from different machines are
// comparable as ratios. Rows are interleaved frame by frame over the same drive.
//   render_frame_bench [--frames 120] [--width 1280] [--height 720]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <epoxy/gl.h>
#include <glm/gtc/quaternion.hpp>

#include "render/EglContext.h"
#include "render/GameScene.h"
#include "sim/Autopilot.h"
#include "sim/Simulation.h"

using namespace hd;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Stats {
    std::vector<double> sim, render, readback, total;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}
double p95(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
}
double mean(const std::vector<double>& v) { return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Headless frame-time benchmark of the default scene"};
    int frames = 120, width = 1280, height = 720;
    std::string dataDir = HANDDRIVE_DATA_DIR;
    app.add_option("--frames", frames, "frames per configuration")->check(CLI::Range(10, 100000));
    app.add_option("--width", width)->check(CLI::Range(64, 8192));
    app.add_option("--height", height)->check(CLI::Range(64, 8192));
    app.add_option("--data-dir", dataDir);
    CLI11_PARSE(app, argc, argv);

    auto ctx = EglContext::create(width, height);
    if (!ctx) {
        std::fprintf(stderr, "render_frame_bench: %s\n", ctx.error().c_str());
        return 1;
    }
    auto trackFile = Track::load(trackPath(dataDir, "default"));
    if (!trackFile) {
        std::fprintf(stderr, "render_frame_bench: %s\n", trackFile.error().c_str());
        return 1;
    }
    auto track = std::make_shared<const Track>(std::move(*trackFile));

    struct Config {
        const char* name;
        int msaa;
        int shadow;
        bool hud;
        bool empty;
        float scale = 1.0f;
        bool pip = false;     ///< + picture-in-picture, a new 640x480 picture every frame
        bool avatar = false;  ///< + the virtual person
    };
    const Config configs[] = {
        {"empty frame (baseline)", 4, 0, false, true},
        {"default: MSAA auto, shadows 2048, HUD", -1, 2048, true, false},
        {"MSAA 4x forced", 4, 2048, true, false},
        {"no MSAA, no shadows", 0, 0, true, false},
        {"no MSAA, no HUD", 0, 2048, false, false},
        {"window default on llvmpipe: scene at 0.6 scale", 0, 2048, true, false, 0.6f},
        {"default + picture-in-picture (new picture each frame)", -1, 2048, true, false, 1.0f, true, false},
        {"default + virtual person", -1, 2048, true, false, 1.0f, false, true},
    };
    // The tracking views' inputs: a camera-sized picture (a gradient) and a pose with both hands up.
    std::vector<std::uint8_t> picture(640 * 480 * 3);
    for (std::size_t i = 0; i < picture.size(); ++i) picture[i] = static_cast<std::uint8_t>((i / 3 % 640) * 255 / 639);
    AvatarPose pose;
    pose.right = {-3.0f, 3.0f, true, false};
    pose.left = {3.0f, 1.0f, true, true};
    std::printf("render_frame_bench: %dx%d, %d frames per row, GL renderer: %s\n\n", width, height, frames,
                (*ctx)->rendererName().c_str());
    std::printf("| configuration | median ms | p95 ms | x baseline | simulation | rendering | readback |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    // All configurations render the same simulated frames, interleaved frame by frame, so load from
    // other processes on a shared machine hits every row alike.
    std::vector<std::unique_ptr<GameScene>> scenes;
    for (const Config& cfg : configs) {
        GameSceneSettings s;
        s.dataDir = dataDir;
        s.trackModel = std::filesystem::path(dataDir) / "assets/models/track_default.glb";
        s.render.msaaSamples = cfg.msaa;
        s.render.shadowMapSize = cfg.shadow;
        s.hud = cfg.hud;
        s.render.renderScale = cfg.scale;
        auto scene = GameScene::create(s);
        if (!scene) {
            std::fprintf(stderr, "render_frame_bench: %s\n", scene.error().c_str());
            return 1;
        }
        scenes.push_back(std::move(*scene));
    }
    constexpr std::size_t kConfigs = std::size(configs);
    std::vector<Stats> stats(kConfigs);
    Simulation sim(track);
    const Autopilot pilot(*track, sim.settings().car);
    for (auto& sc : scenes) sc->snapCamera(sim.car());
    ImageData img;
    const int warmup = 5;
    for (int f = 0; f < frames + warmup; ++f) {
        const auto t0 = Clock::now();
        for (int k = 0; k < 4; ++k) sim.step(pilot.drive(sim.car(), sim.trackStatus().projection));
        const double simMs = ms(Clock::now() - t0);
        for (std::size_t c = 0; c < kConfigs; ++c) {
            const auto t1 = Clock::now();
            scenes[c]->updateCamera(1.0f / 60.0f, sim.car());
            if (configs[c].empty) {
                glBindFramebuffer(GL_FRAMEBUFFER, (*ctx)->targetFramebuffer());
                glClearColor(0.5f, 0.6f, 0.8f, 1.0f);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            } else {
                HudData hud;
                hud.speedKmh = sim.car().speedMps * 3.6f;
                hud.gear = sim.car().gear;
                hud.fps = 60.0f;
                hud.checkpointCount = 3;
                const ImageView view{640, 480, picture.data(), PixelOrder::Bgr, f};
                const SceneOverlays overlays{configs[c].pip ? &view : nullptr, configs[c].avatar ? &pose : nullptr};
                scenes[c]->render(sim.car(), (*ctx)->framebufferSize(), (*ctx)->targetFramebuffer(), configs[c].hud ? &hud : nullptr,
                                  1.0f / 60.0f, &overlays);
            }
            glFinish();
            const auto t2 = Clock::now();
            (*ctx)->readPixels(img);
            const auto t3 = Clock::now();
            if (f < warmup) continue;
            stats[c].sim.push_back(simMs);
            stats[c].render.push_back(ms(t2 - t1));
            stats[c].readback.push_back(ms(t3 - t2));
            stats[c].total.push_back(simMs + ms(t3 - t1));
        }
    }
    const double baseline = median(stats[0].total);
    for (std::size_t c = 0; c < kConfigs; ++c) {
        const Stats& st = stats[c];
        const double med = median(st.total);
        const double sum = mean(st.total);
        std::printf("| %s | %.2f | %.2f | %.1f | %.1f %% | %.1f %% | %.1f %% |\n", configs[c].name, med, p95(st.total),
                    baseline > 0.0 ? med / baseline : 1.0, 100.0 * mean(st.sim) / sum, 100.0 * mean(st.render) / sum,
                    100.0 * mean(st.readback) / sum);
    }
    return 0;
}
