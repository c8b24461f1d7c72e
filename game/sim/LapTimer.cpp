#include "sim/LapTimer.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hd {

LapTimer::LapTimer(double lengthM, std::vector<double> checkpointsM)
    : length_(lengthM), checkpoints_(std::move(checkpointsM)) {
    assert(length_ > 0 && "LapTimer needs a positive lap length");
    assert(std::is_sorted(checkpoints_.begin(), checkpoints_.end()) && "checkpoints must be in driving order");
}

bool LapTimer::crossed(double fromS, double delta, double lineS) const {
    // Forward motion from fromS by delta (> 0) crosses lineS if lineS lies in (fromS, fromS + delta],
    // measured along the lap (wrapping at the start/finish line).
    double ahead = std::fmod(lineS - fromS, length_);
    if (ahead < 0) ahead += length_;
    if (ahead == 0.0) ahead = length_;  // standing exactly on the line is not a crossing yet
    return ahead <= delta;
}

void LapTimer::update(double timeS, double sM) {
    if (!prevS_) {
        prevS_ = sM;
        return;
    }
    double delta = std::fmod(sM - *prevS_, length_);
    if (delta > length_ / 2) delta -= length_;
    if (delta <= -length_ / 2) delta += length_;
    const double from = *prevS_;
    prevS_ = sM;
    if (delta <= 0.0 || delta > length_ / 4) return;  // backwards, standing, or a teleport

    // Checkpoints first: a single tick never spans a checkpoint and the line at these speeds and spacings,
    // but the order below would still be right if it did.
    while (next_ < checkpoints_.size() && crossed(from, delta, checkpoints_[next_])) ++next_;
    if (crossed(from, delta, 0.0)) {
        // Times are those of the tick that first lies past the line: at 240 Hz that is within 4.2 ms.
        if (lap_ == 0) {
            lap_ = 1;
            lapStartS_ = timeS;
            next_ = 0;
            lastInvalid_ = false;
        } else if (next_ == checkpoints_.size()) {
            lapTimes_.push_back(timeS - lapStartS_);
            ++lap_;
            lapStartS_ = timeS;
            next_ = 0;
            lastInvalid_ = false;
        } else {
            // A short cut: the lap does not count and timing restarts from here.
            lastInvalid_ = true;
            lapStartS_ = timeS;
            next_ = 0;
        }
    }
}

std::optional<double> LapTimer::bestLap() const {
    if (lapTimes_.empty()) return std::nullopt;
    return *std::min_element(lapTimes_.begin(), lapTimes_.end());
}

}  // namespace hd
