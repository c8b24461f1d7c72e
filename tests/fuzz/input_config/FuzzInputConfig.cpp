// Fuzz target: parseInputConfig (the controls file, assets/config/controls.json).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "input/InputConfig.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto c = parseInputConfig(text, fuzz::kSource);
    if (!c) {
        fuzz::checkOneLineError(c.error());
        return 0;
    }
    for (const auto& k : c->keys.left) fuzz::check(isKnownKeyName(k), "only known key names");
    return 0;
}
