#include "render/TrackMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "render/MeshBuilder.h"

namespace hd {

namespace {

// Small deterministic generator (same numbers on every platform, unlike std distributions).
struct Lcg {
    std::uint32_t state;
    float next() {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    }
    float range(float a, float b) { return a + (b - a) * next(); }
};

ImageData noiseTexture(const char* name, glm::vec3 base, float amount, std::uint32_t seed, int size = 64) {
    ImageData img;
    img.name = name;
    img.width = img.height = size;
    img.rgba.resize(static_cast<std::size_t>(size * size) * 4);
    Lcg r{seed};
    for (int i = 0; i < size * size; ++i) {
        const float n = (r.next() - 0.5f) * amount;
        for (int c = 0; c < 3; ++c)
            img.rgba[static_cast<std::size_t>(i) * 4 + static_cast<std::size_t>(c)] =
                static_cast<std::uint8_t>(std::clamp((base[c] + n) * 255.0f, 0.0f, 255.0f));
        img.rgba[static_cast<std::size_t>(i) * 4 + 3] = 255;
    }
    return img;
}

ImageData stripeTexture(const char* name, glm::vec3 a, glm::vec3 b, int w, int h, bool checker) {
    ImageData img;
    img.name = name;
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<std::size_t>(w * h) * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool first = checker ? ((x * 2 / w + y * 2 / h) % 2 == 0) : (y < h / 2);
            const glm::vec3 c = first ? a : b;
            std::uint8_t* p = &img.rgba[static_cast<std::size_t>(y * w + x) * 4];
            for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(c[k] * 255.0f);
            p[3] = 255;
        }
    return img;
}

// A strip between two lateral offsets along the kept rows; v runs along the lap in metres / vScale.
void addStrip(MeshPrimitive& p, const Track& t, const std::vector<std::size_t>& rows, float lat0, float lat1, float lift,
              float vScale, float uRepeat) {
    const std::size_t v0 = p.positions.size(), i0 = p.indices.size();
    const auto& smp = t.samples();
    for (std::size_t k = 0; k <= rows.size(); ++k) {
        const std::size_t r = rows[k % rows.size()];
        const double s = k == rows.size() ? t.length() : smp[r].s;
        for (float lat : {lat0, lat1}) {
            p.positions.push_back(t.surfacePoint(s, lat) + glm::vec3(0.0f, lift, 0.0f));
            p.normals.push_back(glm::vec3(0, 1, 0));
            p.uvs.push_back({lat == lat0 ? 0.0f : uRepeat, static_cast<float>(s) / vScale});
        }
    }
    for (std::uint32_t k = 0; k < rows.size(); ++k) {
        const auto a = static_cast<std::uint32_t>(v0) + 2 * k, b = a + 1, c = a + 2, d = a + 3;
        p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
    }
    computeNormals(p, v0, i0);
    // Keep the strip facing up whichever way round the lateral offsets were given.
    if (p.normals[v0].y < 0.0f) {
        for (std::size_t i = i0; i + 2 < p.indices.size(); i += 3) std::swap(p.indices[i + 1], p.indices[i + 2]);
        computeNormals(p, v0, i0);
    }
}

// Vertical barrier wall at a lateral offset: inner face, top, outer face.
void addBarrier(MeshPrimitive& p, const Track& t, const std::vector<std::size_t>& rows, float lat, float height, float thickness) {
    const float side = lat > 0.0f ? 1.0f : -1.0f;
    const float inner = lat, outer = lat + side * thickness;
    const auto& smp = t.samples();
    // Faces built as strips of quads between consecutive rows: (lateral a, height a) -> (lateral b, height b).
    const float prof[4][2] = {{inner, 0.0f}, {inner, height}, {outer, height}, {outer, 0.0f}};
    for (int f = 0; f < 3; ++f) {
        const std::size_t v0 = p.positions.size(), i0 = p.indices.size();
        for (std::size_t k = 0; k <= rows.size(); ++k) {
            const std::size_t r = rows[k % rows.size()];
            const double s = k == rows.size() ? t.length() : smp[r].s;
            for (int e = 0; e < 2; ++e) {
                const float* q = prof[f + e];
                p.positions.push_back(t.surfacePoint(s, q[0]) + glm::vec3(0.0f, q[1], 0.0f));
                p.normals.push_back(glm::vec3(0, 1, 0));
                p.uvs.push_back({static_cast<float>(s) / 4.0f, q[1] / height});
            }
        }
        for (std::uint32_t k = 0; k < rows.size(); ++k) {
            const auto a = static_cast<std::uint32_t>(v0) + 2 * k, b = a + 1, c = a + 2, d = a + 3;
            if (side > 0.0f) p.indices.insert(p.indices.end(), {a, b, c, b, d, c});
            else p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
        }
        computeNormals(p, v0, i0);
    }
}

float distanceToCentreLine(const Track& t, glm::vec3 p) {
    float best = std::numeric_limits<float>::max();
    for (const auto& s : t.samples()) best = std::min(best, glm::length(glm::vec2(p.x - s.position.x, p.z - s.position.z)));
    return best;
}

}  // namespace

std::vector<std::size_t> trackMeshRows(const Track& track, const TrackSceneryOptions& o) {
    const auto& smp = track.samples();
    std::vector<std::size_t> rows;
    if (smp.empty()) return rows;
    rows.push_back(0);
    double lastS = smp[0].s;
    glm::vec3 lastT = smp[0].tangent;
    float lastBank = smp[0].bankingRad;
    for (std::size_t i = 1; i < smp.size(); ++i) {
        const float turn = std::acos(std::clamp(glm::dot(lastT, smp[i].tangent), -1.0f, 1.0f));
        if (smp[i].s - lastS >= o.maxStraightStepM || turn >= o.maxTurnStepRad || std::fabs(smp[i].bankingRad - lastBank) > 0.01f) {
            rows.push_back(i);
            lastS = smp[i].s;
            lastT = smp[i].tangent;
            lastBank = smp[i].bankingRad;
        }
    }
    return rows;
}

ModelData buildTrackModel(const Track& t, const TrackSceneryOptions& o) {
    ModelData m;
    m.images.push_back(noiseTexture("asphalt", {0.36f, 0.36f, 0.38f}, 0.12f, 11));
    m.images.push_back(noiseTexture("grass", {0.34f, 0.52f, 0.2f}, 0.25f, 12));
    m.images.push_back(stripeTexture("kerb", {0.85f, 0.08f, 0.06f}, {0.95f, 0.95f, 0.95f}, 4, 16, false));
    m.images.push_back(stripeTexture("chequer", {0.05f, 0.05f, 0.05f}, {0.95f, 0.95f, 0.95f}, 16, 16, true));
    m.images.push_back(stripeTexture("barrier", {0.85f, 0.85f, 0.88f}, {0.1f, 0.25f, 0.65f}, 4, 8, false));
    const int asphalt = addMaterial(m, "asphalt", {0.32f, 0.32f, 0.34f, 1.0f}, 0.0f, 0.85f, {}, false, 0);
    const int grass = addMaterial(m, "grass", {0.42f, 0.6f, 0.32f, 1.0f}, 0.0f, 0.95f, {}, false, 1);
    const int kerb = addMaterial(m, "kerb", {1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, 0.6f, {}, false, 2);
    const int chequer = addMaterial(m, "chequer", {1.0f, 1.0f, 1.0f, 1.0f}, 0.0f, 0.7f, {}, false, 3);
    const int barrier = addMaterial(m, "barrier", {0.9f, 0.9f, 0.9f, 1.0f}, 0.4f, 0.4f, {}, false, 4);
    const int paint = addMaterial(m, "line_paint", {0.85f, 0.85f, 0.82f, 1.0f}, 0.0f, 0.6f);
    const int steel = addMaterial(m, "gantry", {0.25f, 0.27f, 0.3f, 1.0f}, 0.6f, 0.4f);
    const int cone = addMaterial(m, "cone", {0.95f, 0.35f, 0.02f, 1.0f}, 0.0f, 0.6f);
    const int bark = addMaterial(m, "bark", {0.25f, 0.16f, 0.09f, 1.0f}, 0.0f, 0.9f);
    const int leaves = addMaterial(m, "leaves", {0.09f, 0.28f, 0.08f, 1.0f}, 0.0f, 0.9f);
    const int wall = addMaterial(m, "building", {0.62f, 0.58f, 0.52f, 1.0f}, 0.0f, 0.8f);
    const int roof = addMaterial(m, "roof", {0.35f, 0.12f, 0.1f, 1.0f}, 0.0f, 0.7f);
    const int windowMat = addMaterial(m, "windows", {0.1f, 0.14f, 0.2f, 1.0f}, 0.3f, 0.15f);

    const auto rows = trackMeshRows(t, o);
    const TrackSample& s0 = t.samples().front();
    const float hw = s0.halfWidth, kw = s0.kerbWidth, bo = s0.barrierOffset;
    const float barrierH = static_cast<float>(t.definition().barrierHeight);

    MeshPrimitive road, lines, kerbs, ground, walls, gantry, cones, trunks, crowns, houses, roofs, windows, start;
    road.material = asphalt;
    lines.material = paint;
    kerbs.material = kerb;
    ground.material = grass;
    walls.material = barrier;
    gantry.material = steel;
    cones.material = cone;
    trunks.material = bark;
    crowns.material = leaves;
    houses.material = wall;
    roofs.material = roof;
    windows.material = windowMat;
    start.material = chequer;

    // Road surface: u across (0..1 = 8 m of texture), v along the lap every 8 m.
    addStrip(road, t, rows, -hw, hw, 0.0f, 3.0f, 2.0f * hw / 3.0f);
    for (float side : {1.0f, -1.0f}) {
        addStrip(lines, t, rows, side * (hw - 0.45f), side * (hw - 0.3f), 0.004f, 8.0f, 1.0f);
        // Kerb blocks 2 m long: the stripe texture repeats every 4 m (red 2 m, white 2 m).
        addStrip(kerbs, t, rows, side * hw, side * (hw + kw), 0.012f, 4.0f, 1.0f);
        addStrip(ground, t, rows, side * (hw + kw), side * bo, -0.005f, 6.0f, (bo - hw - kw) / 6.0f);
        addBarrier(walls, t, rows, side * bo, barrierH, 0.3f);
    }
    // The kerb strip rows are far apart on straights: texture v follows arc length, so it still
    // alternates every 2 m. Same for the road.

    // Ground beyond the barriers: a large grass plane slightly below the track.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const auto& s : t.samples()) {
        lo = glm::min(lo, s.position);
        hi = glm::max(hi, s.position);
    }
    const float margin = 600.0f;
    const glm::vec3 c = 0.5f * (lo + hi);
    const glm::vec3 half = 0.5f * (hi - lo) + glm::vec3(margin, 0.0f, margin);
    {
        const std::size_t v0 = ground.positions.size();
        const auto base = static_cast<std::uint32_t>(v0);
        const float y = -0.03f;
        const glm::vec3 corners[4] = {{c.x - half.x, y, c.z - half.z}, {c.x + half.x, y, c.z - half.z},
                                      {c.x + half.x, y, c.z + half.z}, {c.x - half.x, y, c.z + half.z}};
        for (const auto& p : corners) {
            ground.positions.push_back(p);
            ground.normals.push_back({0, 1, 0});
            ground.uvs.push_back({p.x / 6.0f, p.z / 6.0f});
        }
        ground.indices.insert(ground.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }

    // Start/finish: chequered line across the road, gantry over it.
    {
        const glm::vec3 p = s0.position, l = s0.left, f = s0.tangent;
        const std::size_t v0 = start.positions.size();
        const auto base = static_cast<std::uint32_t>(v0);
        const float d = 1.0f;
        const glm::vec3 q[4] = {p - l * hw - f * d, p + l * hw - f * d, p + l * hw + f * d, p - l * hw + f * d};
        const glm::vec2 uv[4] = {{0, 0}, {hw, 0}, {hw, 1}, {0, 1}};
        for (int i = 0; i < 4; ++i) {
            start.positions.push_back(q[i] + glm::vec3(0, 0.008f, 0));
            start.normals.push_back({0, 1, 0});
            start.uvs.push_back(uv[i]);
        }
        start.indices.insert(start.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        const float yaw = std::atan2(f.x, f.z);
        const glm::mat4 frame = glm::rotate(glm::translate(glm::mat4(1.0f), p), yaw, glm::vec3(0, 1, 0));
        const float postX = hw + kw + 1.2f, beamY = 6.0f;
        for (float side : {1.0f, -1.0f}) addBox(gantry, glm::translate(frame, {side * postX, beamY * 0.5f, 0.0f}), {0.25f, beamY * 0.5f, 0.25f});
        addBox(gantry, glm::translate(frame, {0.0f, beamY, 0.0f}), {postX + 0.25f, 0.3f, 0.3f});
        addBox(start, glm::translate(frame, {0.0f, beamY - 0.9f, 0.0f}), {postX - 0.3f, 0.6f, 0.05f}, 0.5f);
    }

    // Cones on the inside of tight bends, a few metres from the kerb.
    {
        double lastCone = -1e9;
        for (const auto& s : t.samples()) {
            if (std::fabs(s.curvature) < 1.0f / 60.0f || s.s - lastCone < 25.0) continue;
            lastCone = s.s;
            const float side = s.curvature > 0.0f ? 1.0f : -1.0f;  // inside of the bend
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 p = t.surfacePoint(s.s + k * 1.5, side * (hw + kw + 1.2f));
                addLathe(cones, glm::rotate(glm::translate(glm::mat4(1.0f), p), 1.5708f, glm::vec3(0, 0, 1)),
                         {{0.0f, 0.2f}, {0.05f, 0.2f}, {0.7f, 0.03f}, {0.72f, 0.0f}}, 12);
            }
        }
    }

    // Trees and buildings: random spots beside the lap, kept only if well clear of every part of it.
    Lcg rng{o.seed};
    const auto& smp = t.samples();
    for (int i = 0; i < o.trees; ++i) {
        const auto& s = smp[static_cast<std::size_t>(rng.next() * static_cast<float>(smp.size())) % smp.size()];
        const float side = rng.next() < 0.5f ? -1.0f : 1.0f;
        const glm::vec3 p = s.position + s.left * (side * (bo + rng.range(6.0f, 45.0f)));
        if (distanceToCentreLine(t, p) < bo + 5.0f) continue;
        const float h = rng.range(5.0f, 10.0f), r = rng.range(1.6f, 3.0f);
        const glm::mat4 up = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(p.x, -0.03f, p.z)), 1.5708f, glm::vec3(0, 0, 1));
        addLathe(trunks, up, {{0.0f, 0.25f}, {h * 0.4f, 0.2f}}, 6);
        addLathe(crowns, up, {{h * 0.3f, 0.0f}, {h * 0.3f, r}, {h, 0.0f}}, 9);
    }
    for (int i = 0; i < o.buildings; ++i) {
        const auto& s = smp[static_cast<std::size_t>(rng.next() * static_cast<float>(smp.size())) % smp.size()];
        const float side = rng.next() < 0.5f ? -1.0f : 1.0f;
        const glm::vec3 p = s.position + s.left * (side * (bo + rng.range(20.0f, 70.0f)));
        const glm::vec3 size(rng.range(6.0f, 14.0f), rng.range(4.0f, 12.0f), rng.range(8.0f, 20.0f));
        if (distanceToCentreLine(t, p) < bo + 8.0f + 0.5f * glm::length(glm::vec2(size.x, size.z))) continue;
        const float yaw = std::atan2(s.tangent.x, s.tangent.z);
        const glm::mat4 frame = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(p.x, 0.0f, p.z)), yaw, glm::vec3(0, 1, 0));
        addBox(houses, glm::translate(frame, {0.0f, size.y * 0.5f, 0.0f}), size * 0.5f);
        addBox(roofs, glm::translate(frame, {0.0f, size.y + 0.15f, 0.0f}), {size.x * 0.52f, 0.15f, size.z * 0.52f});
        // A band of windows on each long side.
        for (float wside : {1.0f, -1.0f})
            addBox(windows, glm::translate(frame, {wside * (size.x * 0.5f + 0.02f), size.y * 0.6f, 0.0f}),
                   {0.02f, std::min(1.0f, size.y * 0.15f), size.z * 0.4f});
    }

    Mesh mesh;
    mesh.name = "circuit";
        // Near, screen-filling parts first and the big ground plane last, so depth testing rejects the
    // hidden ground pixels before shading.
    for (auto* p : {&road, &lines, &kerbs, &start, &walls, &gantry, &cones, &trunks, &crowns, &houses, &roofs, &windows, &ground})
        if (!p->indices.empty()) mesh.primitives.push_back(std::move(*p));
    m.meshes.push_back(std::move(mesh));
    addNode(m, "circuit", -1, glm::vec3(0.0f), 0);
    return m;
}

}  // namespace hd
