#pragma once
// OscReceiver: the paper's network thread. It listens on UDP (loopback unless told otherwise),
// checks every datagram with decodeOscPacket, drops duplicated and out-of-order bundles
// (SequenceFilter), and keeps only the newest controls, motion and car state, each in a
// single-slot mailbox the way game/app/LatestValue.h does: readers copy the newest value under a
// short lock and never wait for the network, so the simulation is never stalled by it.
//
// Rate limit: under a flood the thread still drains the socket, so what it keeps is the newest,
// but decodes at most `maxPacketsPerS` (a token bucket); the datagrams it drained without decoding
// are counted in rateLimited.
//
// Receiving uses a plain POSIX socket rather than lo_server: liblo 0.31's server always binds the
// wildcard address, and the receiver must bind to loopback by default. liblo parses every message.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <expected>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "net/OscPacket.h"
#include "net/SequenceFilter.h"

namespace hd {

using NetClock = std::chrono::steady_clock;

struct OscReceiverSettings {
    std::uint16_t port = 9000;  ///< 0: a free port chosen by the system (tests), see port()
    /// Address to bind: empty = loopback (127.0.0.1 and ::1 where there is IPv6); "0.0.0.0" or
    /// "::" for every interface; or one address or host name.
    std::string bindAddress;
    double maxPacketsPerS = 20000.0;  ///< decoded per second at most (burst: a tenth of that)
    double sequenceRestartS = 1.0;    ///< a quiet gap after which sequence numbers may restart
};

/// Datagrams seen and why some were ignored (the debug overlay shows them).
struct OscCounters {
    std::uint64_t received = 0;        ///< every datagram read
    std::uint64_t accepted = 0;        ///< decoded, checked and kept
    std::uint64_t malformed = 0;
    std::uint64_t wrongTypes = 0;
    std::uint64_t unknownAddress = 0;
    std::uint64_t outOfRange = 0;      ///< NaN, infinite or out-of-range values
    std::uint64_t duplicate = 0;       ///< a bundle with the newest sequence number again
    std::uint64_t outOfOrder = 0;      ///< a bundle older than the newest
    std::uint64_t rateLimited = 0;     ///< drained unread: over the rate limit, or superseded by 256 newer ones of one drain
    std::uint64_t missed = 0;          ///< gaps in the sequence numbers (packet loss, or rate limiting)
    /// Every packet ignored for what it contained (not the rate-limited ones).
    std::uint64_t ignored() const { return malformed + wrongTypes + unknownAddress + outOfRange + duplicate + outOfOrder; }
    /// "osc 1200 rx, 3 ignored (1 malformed, ...), 0 rate-limited, 2 missed".
    std::string text() const;
};

/// One kept value with where it came from.
template <typename T>
struct OscReceived {
    T value;
    std::optional<std::uint32_t> sequence;  ///< the bundle's frame sequence number (lone messages: none)
    double timeTagS = 0.0;                  ///< the bundle's time tag, s (the sender's frame time); 0 for a lone message
    NetClock::time_point receivedAt{};      ///< when the receiver read it
    std::uint64_t serial = 0;               ///< counts the values kept in this slot, from 1
};

/// A received frame's motion, with its image size.
struct OscMotion {
    MotionFrame motion;
    int imageWidth = 0, imageHeight = 0;  ///< pixels
};

class OscReceiver {
public:
    /// Binds and starts the thread. One-line errors: "UDP port 9000 on 127.0.0.1 is already in use",
    /// "--osc-bind 'nosuch.invalid' does not resolve: ...".
    static std::expected<std::unique_ptr<OscReceiver>, std::string> open(const OscReceiverSettings& settings);
    ~OscReceiver();  ///< stops and joins the thread
    OscReceiver(const OscReceiver&) = delete;
    OscReceiver& operator=(const OscReceiver&) = delete;

    /// "OSC: listening on UDP 127.0.0.1:9000 and [::1]:9000 (loopback only; --osc-bind ADDRESS for others)".
    const std::string& listening() const { return listening_; }
    std::uint16_t port() const { return port_; }  ///< the port bound

    // ---- from any thread; each copies the newest value under a short lock ------------------
    std::optional<OscReceived<Controls>> latestControls() const;
    std::optional<OscReceived<OscMotion>> latestMotion() const;
    /// The newest /handdrive/car (the peer's car, for a shared world).
    std::optional<OscReceived<OscCarState>> latestCar() const;
    /// Hand-shape events received since the last call (at most 256 kept).
    std::vector<OscShapeEvent> takeShapeEvents();
    /// When the last packet was accepted; none before the first.
    std::optional<NetClock::time_point> lastAcceptedAt() const;
    OscCounters counters() const;

private:
    OscReceiver() = default;
    void loop();
    void handle(const std::uint8_t* data, std::size_t size, NetClock::time_point at);

    std::vector<int> fds_;
    std::uint16_t port_ = 0;
    std::string listening_;
    OscReceiverSettings settings_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
    SequenceFilter sequences_;  ///< the thread's own

    mutable std::mutex mutex_;  ///< guards the fields below
    OscCounters counters_;
    std::optional<OscReceived<Controls>> controls_;
    std::optional<OscReceived<OscMotion>> motion_;
    std::optional<OscReceived<OscCarState>> car_;
    std::deque<OscShapeEvent> shapes_;
    std::optional<NetClock::time_point> lastAcceptedAt_;
};

}  // namespace hd
