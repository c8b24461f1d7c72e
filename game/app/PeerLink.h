#pragma once
// PeerLink: the shared world over the network (`--peer HOST:PORT`). Each instance sends its own car
// to the peer (the /handdrive/car of OSC address space v1, inside a frame bundle, 30 times per
// second of its simulated time) and listens for the peer's on a port of its own (the peer's port
// number unless --peer-port says otherwise; loopback unless --osc-bind). What arrives goes into a
// PeerCar, which the scene and the HUD read through peerDisplay (PeerReplay.h), exactly like the
// --peer-replay ghost: interpolated 100 ms in the past, extrapolated briefly when packets are late.
//
// A packet's local receive time is the local simulated time at which the game loop first saw it
// (the loop polls once per rendered frame): PeerCar maps the sender's clock onto that one.

#include <cstdint>
#include <expected>
#include <memory>
#include <string>

#include "app/PeerReplay.h"
#include "net/OscReceiver.h"
#include "net/OscSender.h"
#include "sim/PeerCar.h"

namespace hd {

class PeerLink {
public:
    /// `peer`: "HOST:PORT" to send to; `listenPort`: 0 = the same port number as the peer's;
    /// `bindAddress`: empty = loopback. The error is one line naming the option and what failed.
    static std::expected<std::unique_ptr<PeerLink>, std::string> open(const std::string& peer, int listenPort,
                                                                      const std::string& bindAddress,
                                                                      PeerCarSettings settings = {});

    /// Sends the own car when 1/30 s of local time has passed since the last one.
    void sendOwn(const CarState& car, int lap, double localTimeS);
    /// Takes the newest packet into the peer car (if a new one came) and says what to show.
    PeerDisplay display(const Track* track, int ownLap, double ownS, float ownSpeedMps, double localTimeS);
    PeerDisplay display(const Simulation& own, double localTimeS);

    /// Where it sends and listens, for the start-up line.
    std::string describe() const;
    const PeerCar& car() const { return car_; }
    const OscReceiver& receiver() const { return *receiver_; }

private:
    PeerLink(std::unique_ptr<OscSender> sender, std::unique_ptr<OscReceiver> receiver, PeerCarSettings settings)
        : sender_(std::move(sender)), receiver_(std::move(receiver)), car_(settings) {}
    void take(double localTimeS);

    std::unique_ptr<OscSender> sender_;
    std::unique_ptr<OscReceiver> receiver_;
    PeerCar car_;
    std::uint64_t lastSerial_ = 0;
    double nextSendS_ = 0.0;
    std::int64_t sentFrames_ = 0;
};

}  // namespace hd
