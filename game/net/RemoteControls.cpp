#include "net/RemoteControls.h"

#include <algorithm>
#include <cstdio>

namespace hd {

void RemoteControls::received(const Controls& controls, double atS) {
    last_ = sanitized(controls);
    lastAtS_ = atS;
    any_ = true;
}

Controls RemoteControls::at(double nowS) {
    Controls c;
    if (!any_) {
        link_ = Link::Waiting;
        c.zone = PedalZone::Neutral;
        status_ = "network: waiting for packets";
        return c;
    }
    const double quietS = std::max(0.0, nowS - lastAtS_);
    if (quietS < settings_.silentAfterS) {
        link_ = Link::Live;
        status_.clear();
        return last_;
    }
    const double intoS = quietS - settings_.silentAfterS;
    const bool braking = intoS >= settings_.brakeAfterS;
    link_ = braking ? Link::Braking : Link::Silent;
    // The wheel returns to centre over the Neutral phase, so the car is straight when it brakes.
    const double left = settings_.brakeAfterS > 0.0 ? std::clamp(1.0 - intoS / settings_.brakeAfterS, 0.0, 1.0) : 0.0;
    c.steer = static_cast<float>(last_.steer * left);
    if (braking) {
        c.zone = PedalZone::Brake;
        c.brake = 1.0f;
    } else {
        c.zone = PedalZone::Neutral;
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "network: no packets for %.1f s: %s", quietS, braking ? "braking" : "neutral");
    status_ = buf;
    return c;
}

}  // namespace hd
