// Fuzz target: Track::fromJson (track files, assets/tracks/README.md), including the geometry it
// builds from an accepted file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/Track.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto t = Track::fromJson(text, fuzz::kSource);
    if (!t) {
        fuzz::checkOneLineError(t.error());
        return 0;
    }
    fuzz::check(std::isfinite(t->length()) && t->length() > 0.0, "a track has a finite positive length");
    const TrackProjection p = t->project(t->surfacePoint(t->length() * 0.25, 1.0));
    fuzz::check(std::isfinite(p.s) && std::isfinite(p.lateral), "projection is finite");
    return 0;
}
