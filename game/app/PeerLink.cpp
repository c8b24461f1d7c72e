#include "app/PeerLink.h"

#include <glm/vec3.hpp>

#include "net/HostPort.h"

namespace hd {

namespace {
constexpr double kSendIntervalS = 1.0 / 30.0;  // the rate of a camera's frames: enough to interpolate
}

std::expected<std::unique_ptr<PeerLink>, std::string> PeerLink::open(const std::string& peer, int listenPort,
                                                                     const std::string& bindAddress, PeerCarSettings settings) {
    auto to = parseHostPort(peer);
    if (!to) return std::unexpected("--peer " + to.error());
    if (listenPort < 0 || listenPort > 65535)
        return std::unexpected("--peer-port " + std::to_string(listenPort) + ": expected a port 1..65535 (0 = the peer's)");
    auto sender = OscSender::open(*to);
    if (!sender) return std::unexpected("--peer: " + sender.error());
    OscReceiverSettings rs;
    rs.port = listenPort == 0 ? to->port : static_cast<std::uint16_t>(listenPort);
    rs.bindAddress = bindAddress;
    auto receiver = OscReceiver::open(rs);
    if (!receiver) return std::unexpected("--peer-port " + std::to_string(rs.port) + ": " + receiver.error());
    return std::unique_ptr<PeerLink>(new PeerLink(std::move(*sender), std::move(*receiver), settings));
}

void PeerLink::sendOwn(const CarState& car, int lap, double localTimeS) {
    if (localTimeS + 1e-9 < nextSendS_) return;
    nextSendS_ = localTimeS + kSendIntervalS;
    OscFrame f;
    f.motion.frameIndex = sentFrames_++;
    f.motion.timeS = localTimeS;
    for (PartId p : kAllParts) f.motion[p].part = p;
    f.car = OscCarState{localTimeS, car.position.x, car.position.y, car.position.z, car.yawRad, car.speedMps, lap};
    sender_->sendFrame(f);
}

void PeerLink::take(double localTimeS) {
    const auto got = receiver_->latestCar();
    if (!got || got->serial == lastSerial_) return;
    lastSerial_ = got->serial;
    PeerCarSample s;
    // Lone /handdrive/car messages (an OSC tool, not a HandDrive) carry no sequence: the receive
    // order is then the only order there is.
    s.sequence = got->sequence.value_or(static_cast<std::uint32_t>(got->serial));
    s.sentTimeS = got->value.timeS;
    s.receivedTimeS = localTimeS;
    s.position = glm::vec3(got->value.x, got->value.y, got->value.z);
    s.yawRad = got->value.yawRad;
    s.speedMps = got->value.speedMps;
    s.lap = got->value.lap;
    car_.receive(s);
}

PeerDisplay PeerLink::display(const Track* track, int ownLap, double ownS, float ownSpeedMps, double localTimeS) {
    take(localTimeS);
    return peerDisplay(car_, track, ownLap, ownS, ownSpeedMps, localTimeS);
}

PeerDisplay PeerLink::display(const Simulation& own, double localTimeS) {
    take(localTimeS);
    return peerDisplay(car_, own, localTimeS);
}

std::string PeerLink::describe() const {
    return "peer: sending the car to " + sender_->destination() + "; " + receiver_->listening();
}

}  // namespace hd
