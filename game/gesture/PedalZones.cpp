#include "gesture/PedalZones.h"

#include <algorithm>
#include <cmath>

namespace hd {

namespace {

// Zones top to bottom, by index 0..3.
constexpr std::array<PedalZone, 4> kTopToBottom = {PedalZone::Forward, PedalZone::Neutral, PedalZone::Brake,
                                                   PedalZone::Reverse};

int indexOf(PedalZone z) {
    for (int i = 0; i < 4; ++i)
        if (kTopToBottom[static_cast<std::size_t>(i)] == z) return i;
    return 1;
}

}  // namespace

PedalZone zoneAt(float h, const PedalZoneSettings& s) {
    int k = 0;
    while (k < 3 && h > s.bordersFaceRadii[static_cast<std::size_t>(k)]) ++k;
    return kTopToBottom[static_cast<std::size_t>(k)];
}

PedalChoice pedalsFor(PedalZone zone, float h, const PedalZoneSettings& s) {
    PedalChoice c;
    c.zone = zone;
    const auto& b = s.bordersFaceRadii;
    if (zone == PedalZone::Forward) {
        const float span = std::max(s.forwardFullDepthFaceRadii, 1e-3f);
        c.depth = std::clamp((b[0] - h) / span, 0.0f, 1.0f);
        c.throttle = s.minThrottle + (1.0f - s.minThrottle) * c.depth;
    } else if (zone == PedalZone::Brake) {
        const float span = std::max(b[2] - b[1], 1e-3f);
        c.depth = std::clamp((h - b[1]) / span, 0.0f, 1.0f);
        c.brake = s.minBrake + (1.0f - s.minBrake) * c.depth;
    } else if (zone == PedalZone::Reverse) {
        c.throttle = 1.0f;
    }
    return c;
}

float heightFor(PedalZone zone, float depth, const PedalZoneSettings& s) {
    const auto& b = s.bordersFaceRadii;
    depth = std::clamp(depth, 0.0f, 1.0f);
    switch (zone) {
        case PedalZone::Forward: return b[0] - depth * s.forwardFullDepthFaceRadii;
        case PedalZone::Brake: return b[1] + depth * (b[2] - b[1]);
        case PedalZone::Reverse: return b[2] + 0.5f * (b[2] - b[1]);
        case PedalZone::Neutral:
        case PedalZone::None: break;
    }
    return 0.5f * (b[0] + b[1]);
}

PedalChoice PedalZones::update(float h) {
    if (!std::isfinite(h)) return pedalsFor(zone_, h, settings_);
    const auto& b = settings_.bordersFaceRadii;
    const float hy = settings_.hysteresisFaceRadii;
    if (!primed_) {
        zone_ = zoneAt(h, settings_);
        primed_ = true;
    } else {
        // Step one zone at a time, each step needing the border passed by the hysteresis band, so
        // a fast move across two zones still lands in the right one within the same frame.
        int k = indexOf(zone_);
        while (k < 3 && h > b[static_cast<std::size_t>(k)] + hy) ++k;
        while (k > 0 && h < b[static_cast<std::size_t>(k - 1)] - hy) --k;
        zone_ = kTopToBottom[static_cast<std::size_t>(k)];
    }
    return pedalsFor(zone_, h, settings_);
}

}  // namespace hd
