// libFuzzer entry for the motion recording's parser (game/app/MotionRecording.h): any bytes either
// fail with one line, or parse into records that are safe to hand to the simulation (every
// Controls valid, ticks in order, a one-line damage message). Seeds in corpus/.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "app/MotionRecording.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string error;
    const auto r = hd::parseMotionRecording(text, hd::fuzz::kSource, &error);
    if (!r) {
        hd::fuzz::checkOneLineError(error);
        return 0;
    }
    std::uint64_t last = 0;
    for (const auto& c : r->controls) {
        hd::fuzz::check(hd::isValid(c.controls) && c.tick >= last, "controls valid, ticks in order");
        last = c.tick;
    }
    hd::fuzz::check(r->damage.find('\n') == std::string::npos, "damage is one line");
    hd::fuzz::check(r->complete == r->damage.empty() || r->damage.find("nothing may follow") != std::string::npos,
                    "complete exactly when undamaged");
    (void)hd::damageMessage(*r, hd::fuzz::kSource);
    return 0;
}
