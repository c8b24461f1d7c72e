#pragma once
// Surface: what a tyre is standing on, and how that changes grip and rolling drag.

#include <cstdint>
#include <string_view>

namespace hd {

enum class Surface : std::uint8_t {
    Asphalt,  ///< the road itself
    Kerb,     ///< painted kerb strips at both road edges
    Grass,    ///< run-off between the kerb and the barrier
};

/// Tyre/ground figures for one surface. Defaults are for asphalt.
struct SurfaceProperties {
    float friction = 1.1f;            ///< tyre friction coefficient mu (peak force / normal load), dry asphalt ~1.1
    float rollingResistance = 0.012f; ///< rolling resistance coefficient Crr (drag force / normal load)
};

/// Real-world figures: a modern summer tyre on dry asphalt peaks at mu ~1.1 (what lets a compact with ABS
/// stop from 100 km/h in ~36 m, a mean 1.06 g), Crr ~0.012; painted kerbs are slicker and bumpier;
/// grass mu ~0.5-0.6 and Crr ~0.05-0.1 (soft ground the tyre sinks into).
constexpr SurfaceProperties surfaceProperties(Surface s) {
    switch (s) {
        case Surface::Asphalt: return {1.1f, 0.012f};
        case Surface::Kerb: return {0.9f, 0.02f};
        case Surface::Grass: return {0.6f, 0.07f};
    }
    return {};
}

/// Lower-case name: "asphalt", "kerb", "grass".
constexpr std::string_view toString(Surface s) {
    switch (s) {
        case Surface::Asphalt: return "asphalt";
        case Surface::Kerb: return "kerb";
        case Surface::Grass: return "grass";
    }
    return "asphalt";
}

}  // namespace hd
