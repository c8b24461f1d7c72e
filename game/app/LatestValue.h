#pragma once
// LatestValue: a single-slot mailbox between two threads. The producer overwrites; the consumer
// takes the newest value. Nothing queues up, so a slow consumer sees fresh data and a fast
// producer never adds lag (a camera frame that was not taken in time is simply dropped).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace hd {

template <typename T>
class LatestValue {
public:
    /// Replaces the value and wakes a waiting consumer.
    void publish(T value) {
        {
            std::lock_guard lock(mutex_);
            value_ = std::move(value);
            ++serial_;
        }
        changed_.notify_all();
    }
    /// A copy of the newest value, if any.
    std::optional<T> latest() const {
        std::lock_guard lock(mutex_);
        return value_;
    }
    /// How many values were ever published.
    std::uint64_t serial() const {
        std::lock_guard lock(mutex_);
        return serial_;
    }
    /// Waits up to `timeout` for a value newer than `seen` (a serial), then returns it and sets
    /// `seen`; std::nullopt on time-out or once closed.
    std::optional<T> waitNewer(std::uint64_t& seen, std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, timeout, [&] { return closed_ || serial_ > seen; });
        if (closed_ || serial_ <= seen) return std::nullopt;
        seen = serial_;
        return value_;
    }
    /// Wakes every waiter for good (shutting down).
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        changed_.notify_all();
    }

private:
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::optional<T> value_;
    std::uint64_t serial_ = 0;
    bool closed_ = false;
};

}  // namespace hd
