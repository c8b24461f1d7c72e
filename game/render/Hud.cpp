#include "render/Hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <epoxy/gl.h>
#include <imgui.h>
// The one GLFW dependency of the renderer: ImGui's own GLFW backend feeds the pause menu mouse and
// keys from the window it is handed. Windows and game input are game/platform's (GlfwWindow).
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace hd {

PedalZone displayedZone(const Controls& c) {
    if (c.zone != PedalZone::None) return c.zone;
    if (c.brake > 0.05f) return PedalZone::Brake;
    if (c.reverse) return PedalZone::Reverse;
    if (c.throttle > 0.05f) return PedalZone::Forward;
    return PedalZone::Neutral;
}

std::string formatLapTime(double s) {
    if (!std::isfinite(s) || s < 0.0) return "--:--.---";
    const auto ms = static_cast<long long>(std::llround(s * 1000.0));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld.%03lld", ms / 60000, (ms / 1000) % 60, ms % 1000);
    return buf;
}

namespace {
// Font and panel scale: the HUD is laid out for 720 rows and never shrinks below 60 %.
float hudScale(float rows) { return std::max(0.6f, rows / 720.0f); }
constexpr float kPadPx = 12.0f;  // gap to the frame's edges at scale 1
}  // namespace

float hudTopRightPanelBottomPx(glm::ivec2 size) {
    // One text line (ImGui's default 13 px font, scaled) inside the default 8 px window padding.
    const float scale = hudScale(static_cast<float>(size.y));
    return kPadPx * scale + 13.0f * scale + 2.0f * 8.0f;
}

std::expected<std::unique_ptr<Hud>, std::string> Hud::create(GLFWwindow* window) {
    std::unique_ptr<Hud> h(new Hud());
    IMGUI_CHECKVERSION();
    ImGuiContext* ctx = ImGui::CreateContext();
    h->context_ = ctx;
    ImGui::SetCurrentContext(ctx);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini littering the working directory
    io.FontGlobalScale = 1.0f;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 6.0f;
    if (window && !ImGui_ImplGlfw_InitForOpenGL(window, true)) return std::unexpected("HUD: ImGui GLFW backend failed to start");
    h->window_ = window;
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        if (window) ImGui_ImplGlfw_Shutdown();
        return std::unexpected("HUD: ImGui OpenGL3 backend failed to start (no GL 3.3 functions?)");
    }
    return h;
}

Hud::~Hud() {
    if (!context_) return;
    ImGui::SetCurrentContext(static_cast<ImGuiContext*>(context_));
    ImGui_ImplOpenGL3_Shutdown();
    if (window_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(static_cast<ImGuiContext*>(context_));
}

namespace {

void steeringIcon(ImDrawList* dl, ImVec2 c, float r, float steer) {
    const float a = steer * 2.4f;  // same mapping as the 3D steering wheel
    const ImU32 rim = IM_COL32(235, 235, 235, 255);
    dl->AddCircle(c, r, rim, 40, r * 0.18f);
    // Three spokes: left, right and down, rotated clockwise for steer right (screen y is down).
    const float angles[3] = {3.14159f, 0.0f, 1.5708f};
    for (float base : angles) {
        const float t = base + a;
        dl->AddLine(c, ImVec2(c.x + std::cos(t) * r, c.y + std::sin(t) * r), rim, r * 0.14f);
    }
    dl->AddCircleFilled(c, r * 0.22f, IM_COL32(200, 40, 40, 255));
    // Top marker shows the wheel's straight-ahead position.
    const float t = -1.5708f + a;
    dl->AddCircleFilled(ImVec2(c.x + std::cos(t) * r, c.y + std::sin(t) * r), r * 0.13f, IM_COL32(255, 200, 0, 255));
}

}  // namespace

HudAction Hud::draw(const HudData& d, glm::ivec2 size, float dtS) {
    ImGui::SetCurrentContext(static_cast<ImGuiContext*>(context_));
    // Auto-sized ImGui windows measure themselves during their first frame and are hidden in it; a
    // headless screenshot may be that frame, so whenever a window appears (first frame, pause menu,
    // a message), lay the frame out once without drawing.
    const int shape = (d.paused ? 1 : 0) | (d.message.empty() ? 0 : 2) | (d.checkpointCount > 0 ? 4 : 0) | (d.debugText.empty() ? 0 : 8) |
                      (d.peerLine.empty() ? 0 : 16);
    if (!warmedUp_ || shape != lastShape_) {
        warmedUp_ = true;
        lastShape_ = shape;
        (void)layout(d, size, dtS);
        ImGui::EndFrame();
    }
    const HudAction action = layout(d, size, dtS);
    ImGui::Render();
    glViewport(0, 0, size.x, size.y);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return action;
}

HudAction Hud::layout(const HudData& d, glm::ivec2 size, float dtS) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui_ImplOpenGL3_NewFrame();
    if (window_) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        io.DisplaySize = ImVec2(static_cast<float>(size.x), static_cast<float>(size.y));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    }
    io.DeltaTime = std::isfinite(dtS) && dtS > 0.0f ? dtS : 1.0f / 60.0f;
    const float scale = hudScale(static_cast<float>(size.y));
    io.FontGlobalScale = scale;
    ImGui::NewFrame();
    HudAction action = HudAction::None;

    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_AlwaysAutoResize;
    const float W = io.DisplaySize.x, H = io.DisplaySize.y, pad = kPadPx * scale;

    // --- Top left: lap, times, checkpoints.
    ImGui::SetNextWindowPos(ImVec2(pad, pad));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##laps", nullptr, fixed);
    ImGui::Text("LAP %d   %s", d.lap, formatLapTime(d.lapTimeS).c_str());
    ImGui::Text("BEST     %s", d.bestLapS ? formatLapTime(*d.bestLapS).c_str() : "--:--.---");
    // In the peer car's paint, so the line reads as that car's.
    if (!d.peerLine.empty()) ImGui::TextColored(ImVec4(0.45f, 0.65f, 1.0f, 1.0f), "%s", d.peerLine.c_str());
    if (d.checkpointCount > 0) {
        char label[32];
        std::snprintf(label, sizeof label, "CP %d/%d", d.checkpoint, d.checkpointCount);
        ImGui::ProgressBar(static_cast<float>(d.checkpoint) / static_cast<float>(d.checkpointCount), ImVec2(160.0f * scale, 0.0f), label);
    }
    ImGui::End();

    // --- Top right: FPS and camera.
    ImGui::SetNextWindowPos(ImVec2(W - pad, pad), 0, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.4f);
    ImGui::Begin("##fps", nullptr, fixed);
    ImGui::Text("%.0f FPS  %s cam", static_cast<double>(d.fps), toString(d.camera));
    ImGui::End();

    // --- Bottom right: speed, gear, steering wheel.
    ImGui::SetNextWindowPos(ImVec2(W - pad, H - pad), 0, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##speed", nullptr, fixed);
    {
        ImGui::SetWindowFontScale(2.2f);
        ImGui::Text("%3.0f", static_cast<double>(std::fabs(d.speedKmh)));
        ImGui::SameLine();
        ImGui::SetWindowFontScale(1.0f);
        ImGui::Text("km/h");
        const char* gear = d.gear < 0 ? "R" : d.gear == 0 ? "N" : nullptr;
        ImGui::SetWindowFontScale(1.6f);
        if (gear) ImGui::Text("GEAR %s", gear);
        else ImGui::Text("GEAR %d", d.gear);
        ImGui::SetWindowFontScale(1.0f);
        const float r = 34.0f * scale;
        ImVec2 p = ImGui::GetCursorScreenPos();
        ImGui::Dummy(ImVec2(2.0f * r + 8.0f, 2.0f * r + 8.0f));
        steeringIcon(ImGui::GetWindowDrawList(), ImVec2(p.x + r + 4.0f, p.y + r + 4.0f), r, d.steer);
    }
    ImGui::End();

    // --- Bottom left: the four pedal zones, top to bottom as the left hand moves (raised = forward).
    ImGui::SetNextWindowPos(ImVec2(pad, H - pad), 0, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##zones", nullptr, fixed);
    {
        struct Z { PedalZone zone; const char* label; ImU32 on; };
        const Z zones[4] = {{PedalZone::Forward, "FORWARD", IM_COL32(40, 200, 70, 255)},
                            {PedalZone::Neutral, "NEUTRAL", IM_COL32(230, 200, 40, 255)},
                            {PedalZone::Brake, "BRAKE", IM_COL32(230, 60, 40, 255)},
                            {PedalZone::Reverse, "REVERSE", IM_COL32(70, 130, 240, 255)}};
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 box(120.0f * scale, 24.0f * scale);
        for (const auto& z : zones) {
            const ImVec2 p = ImGui::GetCursorScreenPos();
            const bool lit = d.zone == z.zone;
            dl->AddRectFilled(p, ImVec2(p.x + box.x, p.y + box.y), lit ? z.on : IM_COL32(60, 60, 60, 200), 4.0f);
            const ImVec2 ts = ImGui::CalcTextSize(z.label);
            dl->AddText(ImVec2(p.x + (box.x - ts.x) * 0.5f, p.y + (box.y - ts.y) * 0.5f),
                        lit ? IM_COL32(0, 0, 0, 255) : IM_COL32(170, 170, 170, 255), z.label);
            ImGui::Dummy(ImVec2(box.x, box.y + 2.0f));
        }
    }
    ImGui::End();

    if (!d.message.empty()) {
        ImGui::SetNextWindowPos(ImVec2(W * 0.5f, pad), 0, ImVec2(0.5f, 0.0f));
        ImGui::SetNextWindowBgAlpha(0.5f);
        ImGui::Begin("##msg", nullptr, fixed);
        ImGui::TextUnformatted(d.message.c_str());
        ImGui::End();
    }

    if (!d.debugText.empty()) {
        ImGui::SetNextWindowPos(ImVec2(pad, H - pad), 0, ImVec2(0.0f, 1.0f));
        ImGui::SetNextWindowBgAlpha(0.6f);
        ImGui::Begin("##debug", nullptr, fixed);
        ImGui::TextUnformatted(d.debugText.c_str());
        ImGui::End();
    }

    if (d.paused) {
        ImGui::SetNextWindowPos(ImVec2(W * 0.5f, H * 0.5f), 0, ImVec2(0.5f, 0.5f));
        ImGui::SetNextWindowBgAlpha(0.85f);
        ImGui::Begin("PAUSED", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                            ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
        const ImVec2 bs(200.0f * scale, 0.0f);
        if (ImGui::Button("Resume (P)", bs)) action = HudAction::Resume;
        if (ImGui::Button("Reset to track (R)", bs)) action = HudAction::Reset;
        if (ImGui::Button("Quit (Esc)", bs)) action = HudAction::Quit;
        ImGui::TextDisabled("C camera  F11 fullscreen");
        ImGui::End();
    }

    return action;
}

}  // namespace hd
