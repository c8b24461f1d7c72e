#include "tracker/HandIdentity.h"

#include <initializer_list>

#include "tracker/ChainModel.h"
#include "tracker/PointMath.h"

namespace hd {

void HandIdentity::reset() {
    mergedFrames_ = 0;
    sinceSeparated_ = HandTrack::kLongAgoFrames;
}

void HandIdentity::update(HandPair& hands, int step) {
    HandTrack& a = hands[0];
    HandTrack& b = hands[1];
    if (!a.active || !b.active) {
        mergedFrames_ = 0;
        return;
    }
    const float d = dist(a.pos, b.pos);
    if (d < tuning_.mergedHandsScale * (a.r + b.r)) {
        mergedFrames_ += step;
        sinceSeparated_ = 0;
        return;
    }
    if (mergedFrames_ == 0) {
        // Clear of each other: remember where each chain ends (towards the elbow).
        for (HandTrack* t : {&a, &b}) updateElbowAnchor(*t, tuning_);
        return;
    }
    // Just separated after overlapping.
    sinceSeparated_ += step;
    if (sinceSeparated_ >= tuning_.separatedFrames) mergedFrames_ = 0;
}

}  // namespace hd
