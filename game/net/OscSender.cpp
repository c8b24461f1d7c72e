#include "net/OscSender.h"

#include <cstring>

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include "net/OscAddressSpace.h"
#include "net/OscEncode.h"

namespace hd {

std::expected<std::unique_ptr<OscSender>, std::string> OscSender::open(const HostPort& to) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(to.port);
    if (const int rc = getaddrinfo(to.host.c_str(), port.c_str(), &hints, &found); rc != 0 || !found)
        return std::unexpected("host '" + to.host + "' in " + to.text() + " does not resolve: " + gai_strerror(rc));
    // IPv4 first: "localhost" then reaches a receiver bound to 127.0.0.1 as well as one on both loopbacks.
    const addrinfo* pick = found;
    for (const addrinfo* a = found; a; a = a->ai_next)
        if (a->ai_family == AF_INET) {
            pick = a;
            break;
        }
    char numeric[INET6_ADDRSTRLEN] = {};
    getnameinfo(pick->ai_addr, pick->ai_addrlen, numeric, sizeof numeric, nullptr, 0, NI_NUMERICHOST);
    std::unique_ptr<OscSender> s(new OscSender());
    s->rawAddress_.assign(reinterpret_cast<const std::uint8_t*>(pick->ai_addr), reinterpret_cast<const std::uint8_t*>(pick->ai_addr) + pick->ai_addrlen);
    s->fd_ = socket(pick->ai_family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    freeaddrinfo(found);
    s->address_ = lo_address_new_with_proto(LO_UDP, numeric, port.c_str());
    if (!s->address_ || s->fd_ < 0) return std::unexpected("cannot open a UDP socket for " + to.text() + ": " + std::strerror(errno));
    const bool v6 = std::strchr(numeric, ':') != nullptr;
    s->destination_ = std::string("udp ") + (v6 ? "[" : "") + numeric + (v6 ? "]" : "") + ":" + port + " (" + to.text() + ")";
    return s;
}

OscSender::~OscSender() {
    if (address_) lo_address_free(address_);
    if (fd_ >= 0) ::close(fd_);
}

void OscSender::count(int rc) { (rc < 0 ? failed_ : sent_)++; }

std::uint32_t OscSender::sendFrame(OscFrame frame, const std::vector<OscShapeEvent>& shapes) {
    const std::uint32_t seq = next_;
    next_ = (next_ + 1) & 0x7fffffffu;
    frame.sequence = seq;
    if (LoBundle b = encodeFrameBundle(frame)) count(lo_send_bundle(address_, b.get()));
    else ++failed_;
    for (OscShapeEvent e : shapes) {
        e.sequence = static_cast<std::int32_t>(seq);
        if (LoMessage m = encodeShapeMessage(e)) count(lo_send_message(address_, std::string(osc::kShapeAddress).c_str(), m.get()));
        else ++failed_;
    }
    return seq;
}

void OscSender::sendControls(const Controls& controls) {
    if (LoMessage m = encodeControlsMessage(controls)) count(lo_send_message(address_, std::string(osc::kControlsAddress).c_str(), m.get()));
    else ++failed_;
}

void OscSender::sendRaw(const void* data, std::size_t size) {
    const auto rc = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(rawAddress_.data()), static_cast<socklen_t>(rawAddress_.size()));
    count(rc < 0 ? -1 : 0);
}

}  // namespace hd
