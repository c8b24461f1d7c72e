#pragma once
// FuzzCheck: what every fuzz target asserts of a loader's answer, beyond "no crash, no leak, no
// undefined behaviour, no exception" (which ASan, UBSan and libFuzzer check by themselves): an
// error is exactly one non-empty line that starts with the source name. A violation aborts, so
// libFuzzer keeps the input as a crash.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace hd::fuzz {

/// The name every target passes as the file name; errors must start with it.
inline constexpr const char* kSource = "fuzz-input";

[[noreturn]] inline void violated(std::string_view what, std::string_view detail) {
    std::fprintf(stderr, "fuzz check failed: %.*s: [%.*s]\n", static_cast<int>(what.size()), what.data(),
                 static_cast<int>(detail.size()), detail.data());
    std::abort();
}

/// Aborts unless `error` is one line "<kSource>...".
inline void checkOneLineError(const std::string& error) {
    if (error.empty()) violated("empty error message", error);
    if (error.find('\n') != std::string::npos || error.find('\r') != std::string::npos)
        violated("error message spans more than one line", error);
    if (error.rfind(kSource, 0) != 0) violated("error message does not start with the file name", error);
}

/// Aborts unless `ok`; for invariants of a successful load.
inline void check(bool ok, std::string_view what) {
    if (!ok) violated("invariant", what);
}

}  // namespace hd::fuzz
