#pragma once
// FixedTimestep: the windowed game's accumulator. Wall-clock time goes in, a whole number of fixed
// simulation ticks comes out, plus how far the display is between the last two ticks. A slow frame
// never makes the physics take a bigger step: it runs more ticks, at most maxTicksPerFrame, and the
// rest of the backlog is dropped (the game slows down instead of spiralling). Pure, header-only.

#include <algorithm>
#include <cmath>

namespace hd {

class FixedTimestep {
public:
    /// dtS: tick length, s (> 0). maxTicksPerFrame: catch-up cap (>= 1).
    explicit FixedTimestep(double dtS, int maxTicksPerFrame = 8) : dt_(dtS), maxTicks_(std::max(1, maxTicksPerFrame)) {}

    /// Adds wallDeltaS seconds of real time (negative or NaN counts as 0) and returns how many ticks to
    /// run now (at most maxTicksPerFrame; whole ticks beyond that are dropped).
    int advance(double wallDeltaS) {
        if (!(wallDeltaS > 0.0)) wallDeltaS = 0.0;
        // A stall longer than a second (a debugger, a dragged window) counts as one second.
        acc_ += std::min(wallDeltaS, 1.0);
        int ticks = 0;
        while (acc_ >= dt_ && ticks < maxTicks_) {
            acc_ -= dt_;
            ++ticks;
        }
        if (acc_ >= dt_) {
            // Keep the fractional part for a smooth alpha; drop the whole ticks we could not run.
            const double backlog = dt_ * std::floor(acc_ / dt_);
            dropped_ += backlog;
            acc_ -= backlog;
        }
        return ticks;
    }

    /// Fraction of a tick accumulated but not yet simulated, [0, 1): the renderer draws
    /// mix(previousCar, car, alpha).
    double alpha() const { return acc_ / dt_; }
    double dt() const { return dt_; }
    /// Real time thrown away by the catch-up cap so far, s.
    double droppedS() const { return dropped_; }
    void reset() { acc_ = 0.0; }

private:
    double dt_;
    int maxTicks_;
    double acc_ = 0.0;
    double dropped_ = 0.0;
};

}  // namespace hd
