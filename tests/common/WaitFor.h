#pragma once
// waitFor: for tests that wait on another thread or a real socket (UDP on loopback). The verdict
// is on what arrived, never on how long it took; the timeout only stops a test that would hang.

#include <chrono>
#include <thread>

namespace hd::test {

/// Polls `done` every millisecond for up to `timeout`; its last answer.
template <typename F>
bool waitFor(F done, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return done();
}

}  // namespace hd::test
