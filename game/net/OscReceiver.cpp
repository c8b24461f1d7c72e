#include "net/OscReceiver.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "net/OscDecode.h"

namespace hd {

std::string OscCounters::text() const {
    return "osc " + std::to_string(received) + " rx, " + std::to_string(ignored()) + " ignored (" + std::to_string(malformed) + " malformed, " +
           std::to_string(wrongTypes) + " wrong tags, " + std::to_string(unknownAddress) + " unknown address, " + std::to_string(outOfRange) +
           " out of range, " + std::to_string(duplicate) + " duplicate, " + std::to_string(outOfOrder) + " out of order), " +
           std::to_string(rateLimited) + " rate-limited, " + std::to_string(missed) + " missed";
}

namespace {

constexpr std::size_t kMaxDatagram = 4096;   // HandDrive's bundles are about 480 bytes; longer ones count as malformed
// The newest datagrams of one drain that may be decoded; older ones of the same drain are
// superseded (counted in rateLimited). Room for a quarter second at 1000 bundles/s while the
// thread is not scheduled (1 MB of buffers).
constexpr std::size_t kKeptPerWake = 256;
constexpr std::size_t kMaxDrainPerWake = 4096;
constexpr int kPollMs = 50;                  // how often the thread looks at stop_
// Room for a burst while the thread is not scheduled (about 2 KB of kernel memory per datagram);
// staleness is no concern, as every wake drains the socket and keeps the newest.
constexpr int kReceiveBufferBytes = 1024 * 1024;

std::string numericName(const sockaddr* a, socklen_t len, std::uint16_t port) {
    char host[INET6_ADDRSTRLEN] = {};
    getnameinfo(a, len, host, sizeof host, nullptr, 0, NI_NUMERICHOST);
    const bool v6 = a->sa_family == AF_INET6;
    return std::string(v6 ? "[" : "") + host + (v6 ? "]" : "") + ":" + std::to_string(port);
}

std::expected<int, std::string> bindOne(const sockaddr* a, socklen_t len, std::uint16_t port, bool optional) {
    const std::string name = numericName(a, len, port);
    const int fd = ::socket(a->sa_family, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) {
        if (optional) return -1;
        return std::unexpected("cannot open a UDP socket for " + name + ": " + std::strerror(errno));
    }
    if (a->sa_family == AF_INET6) {
        const int only = 1;  // ::1 and 127.0.0.1 are separate sockets
        setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &only, sizeof only);
    }
    const int buf = kReceiveBufferBytes;
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
    if (::bind(fd, a, len) != 0) {
        const int err = errno;
        ::close(fd);
        if (optional && err != EADDRINUSE) return -1;  // no IPv6 loopback on this machine
        if (err == EADDRINUSE) return std::unexpected("UDP port " + std::to_string(port) + " on " + name + " is already in use (another receiver? pick another port)");
        return std::unexpected("cannot listen on UDP " + name + ": " + std::strerror(err));
    }
    return fd;
}

/// The port a socket is bound to (port 0 asks the system for a free one).
std::uint16_t boundPort(int fd) {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
    return ntohs(a.ss_family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(&a)->sin6_port : reinterpret_cast<const sockaddr_in*>(&a)->sin_port);
}

}  // namespace

std::expected<std::unique_ptr<OscReceiver>, std::string> OscReceiver::open(const OscReceiverSettings& settings) {
    std::unique_ptr<OscReceiver> r(new OscReceiver());
    r->settings_ = settings;
    r->sequences_ = SequenceFilter(settings.sequenceRestartS);
    r->port_ = settings.port;
    std::vector<std::string> names;
    const auto fail = [&](std::string why) {
        for (int fd : r->fds_) ::close(fd);
        r->fds_.clear();
        return std::unexpected(std::move(why));
    };
    if (settings.bindAddress.empty()) {
        sockaddr_in v4{};
        v4.sin_family = AF_INET;
        v4.sin_port = htons(settings.port);
        v4.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        auto fd4 = bindOne(reinterpret_cast<const sockaddr*>(&v4), sizeof v4, settings.port, false);
        if (!fd4) return fail(fd4.error());
        r->fds_.push_back(*fd4);
        r->port_ = boundPort(*fd4);
        names.push_back(numericName(reinterpret_cast<const sockaddr*>(&v4), sizeof v4, r->port_));
        sockaddr_in6 v6{};
        v6.sin6_family = AF_INET6;
        v6.sin6_port = htons(r->port_);
        v6.sin6_addr = in6addr_loopback;
        auto fd6 = bindOne(reinterpret_cast<const sockaddr*>(&v6), sizeof v6, r->port_, true);
        if (!fd6) return fail(fd6.error());
        if (*fd6 >= 0) {
            r->fds_.push_back(*fd6);
            names.push_back(numericName(reinterpret_cast<const sockaddr*>(&v6), sizeof v6, r->port_));
        }
    } else {
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_DGRAM;
        hints.ai_flags = AI_PASSIVE;
        addrinfo* found = nullptr;
        const std::string port = std::to_string(settings.port);
        if (const int rc = getaddrinfo(settings.bindAddress.c_str(), port.c_str(), &hints, &found); rc != 0 || !found)
            return fail("--osc-bind '" + settings.bindAddress + "' does not resolve: " + gai_strerror(rc));
        auto fd = bindOne(found->ai_addr, found->ai_addrlen, settings.port, false);
        if (fd) {
            r->port_ = boundPort(*fd);
            names.push_back(numericName(found->ai_addr, found->ai_addrlen, r->port_));
        }
        freeaddrinfo(found);
        if (!fd) return fail(fd.error());
        r->fds_.push_back(*fd);
    }
    r->listening_ = "OSC: listening on UDP " + names[0];
    for (std::size_t i = 1; i < names.size(); ++i) r->listening_ += " and " + names[i];
    r->listening_ += settings.bindAddress.empty() ? " (loopback only; --osc-bind ADDRESS to listen elsewhere)" : "";
    r->thread_ = std::thread([p = r.get()] { p->loop(); });
    return r;
}

OscReceiver::~OscReceiver() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    for (int fd : fds_) ::close(fd);
}

void OscReceiver::loop() {
    std::vector<pollfd> polls;
    for (int fd : fds_) polls.push_back(pollfd{fd, POLLIN, 0});
    // The newest datagrams of one drain, in a ring; older ones are overwritten unread.
    std::vector<std::array<std::uint8_t, kMaxDatagram>> ring(kKeptPerWake);
    std::array<std::size_t, kKeptPerWake> sizes{};
    std::array<NetClock::time_point, kKeptPerWake> times{};
    const double rate = std::max(1.0, settings_.maxPacketsPerS);
    const double burst = std::max(1.0, rate * 0.1);
    double tokens = burst;
    auto refilledAt = NetClock::now();
    while (!stop_) {
        if (::poll(polls.data(), polls.size(), kPollMs) <= 0) continue;
        std::size_t drained = 0;
        for (const pollfd& p : polls) {
            if (!(p.revents & POLLIN)) continue;
            while (drained < kMaxDrainPerWake) {
                auto& slot = ring[drained % kKeptPerWake];
                // MSG_TRUNC: the datagram's real length, so an oversized one is seen as such.
                const auto n = ::recv(p.fd, slot.data(), slot.size(), MSG_DONTWAIT | MSG_TRUNC);
                if (n < 0) break;
                sizes[drained % kKeptPerWake] = static_cast<std::size_t>(n);
                times[drained % kKeptPerWake] = NetClock::now();
                ++drained;
            }
        }
        if (drained == 0) continue;
        const auto now = NetClock::now();
        tokens = std::min(burst, tokens + rate * std::chrono::duration<double>(now - refilledAt).count());
        refilledAt = now;
        const std::size_t kept = std::min(drained, kKeptPerWake);
        const std::size_t decode = std::min(kept, static_cast<std::size_t>(std::max(1.0, tokens)));
        tokens = std::max(0.0, tokens - static_cast<double>(decode));
        {
            std::lock_guard lock(mutex_);
            counters_.received += drained;
            counters_.rateLimited += drained - decode;
        }
        for (std::size_t k = drained - decode; k < drained; ++k) {
            const std::size_t i = k % kKeptPerWake;
            handle(ring[i].data(), sizes[i], times[i]);
        }
    }
}

void OscReceiver::handle(const std::uint8_t* data, std::size_t size, NetClock::time_point at) {
    auto count = [&](std::uint64_t OscCounters::*field) {
        std::lock_guard lock(mutex_);
        ++(counters_.*field);
    };
    if (size > kMaxDatagram) return count(&OscCounters::malformed);
    auto decoded = decodeOscPacket(data, size);
    if (!decoded) {
        switch (decoded.error().reason) {
            case OscReject::Malformed: return count(&OscCounters::malformed);
            case OscReject::WrongTypes: return count(&OscCounters::wrongTypes);
            case OscReject::UnknownAddress: return count(&OscCounters::unknownAddress);
            case OscReject::OutOfRange: return count(&OscCounters::outOfRange);
        }
        return;
    }
    DecodedPacket& p = *decoded;
    const double atS = std::chrono::duration<double>(at.time_since_epoch()).count();
    std::uint64_t missed = 0;
    if (p.sequence) {
        const auto before = sequences_.newest();
        switch (sequences_.judge(*p.sequence, atS)) {
            case SequenceFilter::Verdict::Duplicate: return count(&OscCounters::duplicate);
            case SequenceFilter::Verdict::OutOfOrder: return count(&OscCounters::outOfOrder);
            case SequenceFilter::Verdict::New: break;
        }
        if (before) missed = ((*p.sequence - *before) & 0x7fffffffu) - 1;
        if (missed >= 0x40000000u) missed = 0;  // a restarted sender
    }
    std::lock_guard lock(mutex_);
    ++counters_.accepted;
    counters_.missed += missed;
    lastAcceptedAt_ = at;
    const auto keep = [&](auto& slot, auto value) {
        const std::uint64_t serial = slot ? slot->serial + 1 : 1;
        slot.emplace();
        slot->value = std::move(value);
        slot->sequence = p.sequence;
        slot->timeTagS = p.timeTagS;
        slot->receivedAt = at;
        slot->serial = serial;
    };
    if (p.controls) keep(controls_, *p.controls);
    if (p.motion) keep(motion_, OscMotion{*p.motion, p.imageWidth, p.imageHeight});
    if (p.car) keep(car_, *p.car);
    for (const OscShapeEvent& e : p.shapes) {
        if (shapes_.size() >= 256) shapes_.pop_front();
        shapes_.push_back(e);
    }
}

std::optional<OscReceived<Controls>> OscReceiver::latestControls() const {
    std::lock_guard lock(mutex_);
    return controls_;
}
std::optional<OscReceived<OscMotion>> OscReceiver::latestMotion() const {
    std::lock_guard lock(mutex_);
    return motion_;
}
std::optional<OscReceived<OscCarState>> OscReceiver::latestCar() const {
    std::lock_guard lock(mutex_);
    return car_;
}
std::vector<OscShapeEvent> OscReceiver::takeShapeEvents() {
    std::lock_guard lock(mutex_);
    std::vector<OscShapeEvent> out(shapes_.begin(), shapes_.end());
    shapes_.clear();
    return out;
}
std::optional<NetClock::time_point> OscReceiver::lastAcceptedAt() const {
    std::lock_guard lock(mutex_);
    return lastAcceptedAt_;
}
OscCounters OscReceiver::counters() const {
    std::lock_guard lock(mutex_);
    return counters_;
}

}  // namespace hd
