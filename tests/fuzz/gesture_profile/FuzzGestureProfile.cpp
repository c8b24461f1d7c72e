// Fuzz target: parseProfile (the calibration profile `handdrive calibrate` writes), and the
// round trip of what it accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "gesture/GestureProfile.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto p = parseProfile(text, fuzz::kSource);
    if (!p) {
        fuzz::checkOneLineError(p.error());
        return 0;
    }
    fuzz::check(std::isfinite(p->wheel.radius) && p->wheel.radius > 0.0f, "a finite positive wheel radius");
    auto again = parseProfile(serializeProfile(*p), fuzz::kSource);
    if (!again) fuzz::violated("an accepted profile, written back, does not load", again.error());
    return 0;
}
