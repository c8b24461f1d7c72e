// Fuzz target: readMotionCsv (the tracker's and the synthetic generator's motion CSV).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tests/fuzz/FuzzCheck.h"
#include "tracker/MotionCsv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    auto frames = readMotionCsv(in, fuzz::kSource);
    if (!frames) {
        fuzz::checkOneLineError(frames.error());
        return 0;
    }
    for (const MotionFrame& f : *frames) {
        fuzz::check(f.frameIndex >= 0 && std::isfinite(f.timeS), "frame index and time");
        for (const PartEstimate& p : f.parts)
            fuzz::check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.radius) &&
                            std::isfinite(p.rollDeg),
                        "finite part estimates");
    }
    return 0;
}
