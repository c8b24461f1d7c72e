// Fuzz target: deserialize (Controls' text form, the one-line record that replays and the network
// carry), and the round trip of what it accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/Controls.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string error;
    auto c = deserialize(text, &error);
    if (!c) {
        // deserialize's errors are about the record itself; the caller adds where it came from.
        fuzz::checkOneLineError(std::string(fuzz::kSource) + ": " + error);
        return 0;
    }
    fuzz::check(std::isfinite(c->steer) && std::isfinite(c->throttle) && std::isfinite(c->brake), "finite controls");
    auto again = deserialize(serialize(*c));
    fuzz::check(again && *again == *c, "serialize round-trips what deserialize accepted");
    return 0;
}
