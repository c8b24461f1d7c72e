#include "gesture/HandButtons.h"

namespace hd {

void HandButtons::update(const MotionFrame& motion) {
    events_.clear();
    for (PartId hand : {PartId::RightHand, PartId::LeftHand}) {
        const PartEstimate& e = motion[hand];
        if (e.state != TrackState::Tracking || e.shape == HandShape::Unknown) continue;
        HandShape& last = last_[static_cast<std::size_t>(hand)];
        if (last != HandShape::Unknown && e.shape != last) {
            const bool pressed = e.shape == HandShape::Fist;
            const bool right = hand == PartId::RightHand;
            const GameAction action = right ? (pressed ? bindings_.rightFist : bindings_.rightOpen)
                                            : (pressed ? bindings_.leftFist : bindings_.leftOpen);
            events_.push_back({hand, pressed, action, motion.timeS});
        }
        last = e.shape;
    }
}

void HandButtons::reset() {
    last_ = {HandShape::Unknown, HandShape::Unknown};
    events_.clear();
}

}  // namespace hd
