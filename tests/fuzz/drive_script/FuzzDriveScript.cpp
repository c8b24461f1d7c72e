// Fuzz target: DriveScript::parse (drive scripts, game/sim/DRIVE_SCRIPT.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/DriveScript.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto s = DriveScript::parse(text, fuzz::kSource);
    if (!s) {
        fuzz::checkOneLineError(s.error());
        return 0;
    }
    fuzz::check(!s->entries().empty(), "a script has at least one entry");
    double last = -1.0;
    for (const auto& e : s->entries()) {
        fuzz::check(std::isfinite(e.timeS) && e.timeS > last, "times are finite and increase");
        last = e.timeS;
        const Controls& c = e.controls;
        fuzz::check(c.steer >= -1.0f && c.steer <= 1.0f, "steer in -1..1");
        fuzz::check(c.throttle >= 0.0f && c.throttle <= 1.0f && c.brake >= 0.0f && c.brake <= 1.0f, "pedals in 0..1");
        (void)s->at(e.timeS);
    }
    return 0;
}
