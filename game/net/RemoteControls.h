#pragma once
// RemoteControls: the network's failsafe. Controls received over the network go to the car as
// they are while packets keep coming; when the sender goes silent the car is made safe the way the
// gestures do it for a lost hand (game/gesture/GestureControls.h): the pedals go to Neutral at
// once and the steering returns to centre, then Brake (full) `brakeAfterS` later. Control resumes
// with the first packet that comes back.
//
// Pure: the caller passes times, in seconds on any one clock it likes (tests use a made-up one).

#include <string>

#include "sim/Controls.h"

namespace hd {

struct RemoteFailsafeSettings {
    double silentAfterS = 0.25;  ///< no packet for this long = the sender is silent: Neutral, s
    double brakeAfterS = 0.5;    ///< silent this much longer: Brake, s (the gestures' brakeAfterS)
};

class RemoteControls {
public:
    enum class Link {
        Waiting,  ///< nothing received yet (Neutral: a car at rest stays put)
        Live,     ///< packets arrive; their controls apply
        Silent,   ///< Neutral, steering returning to centre
        Braking,  ///< Brake
    };

    explicit RemoteControls(RemoteFailsafeSettings settings = {}) : settings_(settings) {}

    /// Controls that arrived at `atS` (already checked by the decoder).
    void received(const Controls& controls, double atS);
    /// What to apply at `nowS` (>= the last arrival); also updates link() and status().
    Controls at(double nowS);

    Link link() const { return link_; }
    /// One line for the HUD while not Live ("network: no packets for 0.6 s: braking"); empty while Live.
    const std::string& status() const { return status_; }

private:
    RemoteFailsafeSettings settings_;
    Controls last_;
    double lastAtS_ = 0.0;
    bool any_ = false;
    Link link_ = Link::Waiting;
    std::string status_ = "network: waiting for packets";
};

}  // namespace hd
