#pragma once
// HandButtons: hand-shape changes as button events. A hand that was open and is now a fist is a
// press; a fist that opens is a release. Only frames where the hand is measured (Tracking) with a
// known shape count, so an occlusion or an undecided frame never fires an event; the tracker's
// own shape hysteresis already debounces the shape.

#include <array>
#include <vector>

#include "input/HandButtonBindings.h"
#include "tracker/MotionFrame.h"

namespace hd {

struct HandButtonEvent {
    PartId hand = PartId::RightHand;  ///< RightHand or LeftHand
    bool pressed = false;             ///< true: open -> fist; false: fist -> open
    GameAction action = GameAction::None;  ///< what the bindings make of it
    double timeS = 0.0;               ///< the frame's timestamp
};

class HandButtons {
public:
    explicit HandButtons(HandButtonBindings bindings = {}) : bindings_(bindings) {}

    /// Reads both hands' shapes from one frame; events() then holds this frame's events.
    void update(const MotionFrame& motion);
    const std::vector<HandButtonEvent>& events() const { return events_; }
    void reset();

private:
    HandButtonBindings bindings_;
    std::array<HandShape, 2> last_{HandShape::Unknown, HandShape::Unknown};
    std::vector<HandButtonEvent> events_;
};

}  // namespace hd
