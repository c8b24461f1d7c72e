#pragma once
// HandIdentity: which hand is which through overlaps (Fig. 7, 1-a and 1-b). Counts the frames
// the two hands have overlapped and, while they are clear of each other, lets each chain's elbow
// anchor follow its chain (the anchor is what keeps a chain on its own forearm).
//
// A check that swapped the hands when each continued into the other's forearm was tried and
// removed: with a hand lying on the other arm, the skin next to it is that arm, and the check
// swapped correct identities (measured on hands_on_arms).

#include "tracker/HandTrack.h"
#include "tracker/TrackerTuning.h"

namespace hd {

class HandIdentity {
public:
    /// `tuning` must outlive this (Tracker's own copy).
    explicit HandIdentity(const TrackerTuning& tuning) : tuning_(tuning) {}

    void reset();
    /// Once per frame, after both hands and their chains were tracked, `step` nominal frames
    /// (FrameClock) after the last.
    void update(HandPair& hands, int step);

private:
    const TrackerTuning& tuning_;
    int mergedFrames_ = 0;
    int sinceSeparated_ = HandTrack::kLongAgoFrames;  // before any overlap: separated long ago
};

}  // namespace hd
