#pragma once
// OscSender: sends HandDrive's OSC (OscAddressSpace.h) over UDP with liblo: one bundle per tracked
// frame, numbered from 0, then that frame's hand-shape events as their own messages.
//
// Sending never blocks on the receiver and never fails the caller: a datagram that cannot be sent
// (nobody listening, the network down) is counted in failed() and the next frame is tried again.

#include <cstdint>
#include <expected>
#include <memory>
#include <string>
#include <vector>

#include <lo/lo.h>

#include "net/HostPort.h"
#include "net/OscPacket.h"

namespace hd {

class OscSender {
public:
    /// Resolves `to` now, so that a host that does not resolve is one line at start
    /// ("host 'nosuch.invalid' in --osc nosuch.invalid:9000 does not resolve: ...").
    static std::expected<std::unique_ptr<OscSender>, std::string> open(const HostPort& to);
    ~OscSender();
    OscSender(const OscSender&) = delete;
    OscSender& operator=(const OscSender&) = delete;

    /// Sends `frame` (its sequence is replaced by this sender's next number) and then `shapes`
    /// (their sequence set to the frame's). Returns the sequence number used.
    std::uint32_t sendFrame(OscFrame frame, const std::vector<OscShapeEvent>& shapes = {});
    /// A lone /handdrive/controls message (no bundle, no sequence), as any OSC tool would send.
    void sendControls(const Controls& controls);
    /// Sends bytes as they are (tests and the benchmark send faulty packets this way).
    void sendRaw(const void* data, std::size_t size);

    std::uint64_t sent() const { return sent_; }      ///< datagrams sent
    std::uint64_t failed() const { return failed_; }  ///< datagrams that could not be sent
    /// "udp 127.0.0.1:9000 (localhost:9000)".
    const std::string& destination() const { return destination_; }

private:
    OscSender() = default;
    void count(int rc);

    lo_address address_ = nullptr;
    int fd_ = -1;  ///< for sendRaw
    std::vector<std::uint8_t> rawAddress_;
    std::uint32_t next_ = 0;
    std::uint64_t sent_ = 0, failed_ = 0;
    std::string destination_;
};

}  // namespace hd
