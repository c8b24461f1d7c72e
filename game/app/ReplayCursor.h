#pragma once
// ReplayCursor: walks a motion recording alongside the simulation it is replayed into, handing out
// the controls, resets and motion frames due at each tick (`handdrive replay`, and a recording
// played as the peer car by --peer-replay).

#include <cstddef>
#include <cstdint>

#include "app/DriveSession.h"
#include "app/MotionRecording.h"

namespace hd {

/// Walks the recording alongside the simulation: the controls, resets and motion due at each tick.
class ReplayCursor {
public:
    /// Both must outlive the cursor; `s` is a fresh session built from the recording's header.
    ReplayCursor(const MotionRecording& r, DriveSession& s) : r_(r), s_(s) { current_.zone = PedalZone::Neutral; }

    /// The controls for the tick about to run, after the resets recorded before it.
    Controls next() {
        const std::uint64_t tick = s_.simulation().tick();
        while (reset_ < r_.resets.size() && r_.resets[reset_] <= tick) {
            if (r_.resets[reset_++] == tick) s_.resetToTrack();
        }
        while (controls_ < r_.controls.size() && r_.controls[controls_].tick <= tick) current_ = r_.controls[controls_++].controls;
        while (motion_ < r_.motion.size() && r_.motion[motion_].tick <= tick) lastMotion_ = &r_.motion[motion_++].motion;
        return current_;
    }
    bool finished() const { return s_.simulation().tick() >= r_.playableTicks; }
    /// The motion frame taken last (null before the first).
    const MotionFrame* lastMotion() const { return lastMotion_; }

private:
    const MotionRecording& r_;
    DriveSession& s_;
    std::size_t controls_ = 0, motion_ = 0, reset_ = 0;
    Controls current_;
    const MotionFrame* lastMotion_ = nullptr;
};

}  // namespace hd
