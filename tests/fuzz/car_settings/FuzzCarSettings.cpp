// Fuzz target: parseCarSettings (car files, assets/cars/).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/CarSettingsFile.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto s = parseCarSettings(text, fuzz::kSource);
    if (!s) {
        fuzz::checkOneLineError(s.error());
        return 0;
    }
    fuzz::check(std::isfinite(s->massKg) && s->massKg > 0.0f, "mass is finite and positive");
    fuzz::check(s->torqueCurve.size() >= 2 && !s->gearRatios.empty(), "a torque curve and gears");
    return 0;
}
