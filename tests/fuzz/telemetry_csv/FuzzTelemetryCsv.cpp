// Fuzz target: parseTelemetryCsv (a drive's telemetry, read back by `handdrive-synth --perform`).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tests/fuzz/FuzzCheck.h"
#include "tools/synth/TelemetryCsv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    auto rows = synth::parseTelemetryCsv(in, fuzz::kSource);
    if (!rows) {
        fuzz::checkOneLineError(rows.error());
        return 0;
    }
    fuzz::check(!rows->empty(), "at least one row");
    for (const auto& r : *rows) fuzz::check(std::isfinite(r.timeS) && std::isfinite(r.speedMps), "finite rows");
    const auto s = synth::sampleAt(*rows, rows->front().timeS + 0.5);
    fuzz::check(std::isfinite(s.controls.steer), "finite interpolation");
    return 0;
}
