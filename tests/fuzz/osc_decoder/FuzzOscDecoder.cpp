// libFuzzer target for the OSC receiver's decoder (game/net/OscDecode.h): any bytes in, never a
// crash, a hang, an out-of-bounds read, a leak or undefined behaviour, and every accepted packet
// holds only finite, in-range values (what the receiver would hand to the game).

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "net/OscDecode.h"
#include "sim/Controls.h"

namespace {

void check(bool ok) {
    if (!ok) std::abort();  // the decoder accepted something it promised to reject
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto decoded = hd::decodeOscPacket(data, size);
    if (!decoded) return 0;
    if (decoded->controls) check(hd::isValid(*decoded->controls));
    if (decoded->motion) {
        check(decoded->sequence.has_value());
        for (const hd::PartEstimate& p : decoded->motion->parts) {
            check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.radius) && std::isfinite(p.z));
            check(p.confidence >= 0.0f && p.confidence <= 1.0f);
            check(std::isfinite(p.rollDeg));
        }
        check(std::isfinite(decoded->motion->timeS) && decoded->motion->timeS >= 0.0);
    }
    if (decoded->car) check(std::isfinite(decoded->car->x) && std::isfinite(decoded->car->speedMps) && std::isfinite(decoded->car->timeS));
    return 0;
}
