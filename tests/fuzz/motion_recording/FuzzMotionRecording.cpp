// libFuzzer entry for the motion recording's parser (game/app/MotionRecording.h): any bytes either
// fail with one line, or parse into records that are safe to hand to the simulation (every
// Controls valid, ticks in order, a one-line damage message). Seeds in corpus/.
//
// Not yet in the build; by hand, from the repository root:
//   clang++-19 -std=c++23 -g -O1 -fsanitize=fuzzer,address,undefined -Igame -I. \
//     tests/fuzz/motion_recording/FuzzMotionRecording.cpp game/app/MotionRecording.cpp \
//     tracker/MotionFrame.cpp game/sim/Controls.cpp -o /tmp/fuzz_motion_recording
//   /tmp/fuzz_motion_recording tests/fuzz/motion_recording/corpus -max_total_time=60

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "app/MotionRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string error;
    const auto r = hd::parseMotionRecording(text, "fuzz", &error);
    if (!r) {
        if (error.empty() || error.find('\n') != std::string::npos) std::abort();
        return 0;
    }
    std::uint64_t last = 0;
    for (const auto& c : r->controls) {
        if (!hd::isValid(c.controls) || c.tick < last) std::abort();
        last = c.tick;
    }
    if (r->damage.find('\n') != std::string::npos) std::abort();
    if (r->complete != r->damage.empty() && r->damage.find("nothing may follow") == std::string::npos) std::abort();
    (void)hd::damageMessage(*r, "fuzz");
    return 0;
}
