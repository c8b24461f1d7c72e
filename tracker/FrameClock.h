#pragma once
// FrameClock: the tracker's time in nominal frames, read from each frame's timestamp. The
// tracker's dynamics (velocity in pixels per nominal frame, damping per nominal frame, occlusion
// and overlap counts, detector retries, skin adaptation) were tuned at 30 fps; counting nominal
// frames elapsed, rather than calls, keeps them right at another camera rate or over dropped
// frames. At the nominal rate every frame advances exactly one, so nothing changes there.

#include <cstdint>

namespace hd {

class FrameClock {
public:
    /// `nominalRateHz`: frames per second the dynamics were tuned at (> 0).
    explicit FrameClock(double nominalRateHz) : rateHz_(nominalRateHz) {}

    /// Advances to a frame stamped `timeS` (seconds) and returns the nominal frames elapsed since
    /// the previous frame: the gap times the nominal rate, rounded, at least 1 and at most
    /// kMaxStep. 1 on the first frame, and when a timestamp is not finite or time did not advance
    /// (a clip restarted, a source without timestamps).
    int advance(double timeS);
    /// Nominal frames elapsed at the last advance (1 before any).
    int step() const { return step_; }
    /// Nominal frames since the start, the current frame included (1 after the first advance).
    std::int64_t now() const { return now_; }
    /// True when the last advance reached or passed a multiple of `period` nominal frames (a
    /// period < 1 counts as 1). At one frame per advance: now() % period == 0.
    bool reached(std::int64_t period) const;
    /// Back to before the first frame.
    void reset();

    /// Largest step one advance reports (a long gap: everything predicted is stale anyway).
    static constexpr int kMaxStep = 1000;

private:
    double rateHz_;
    double lastS_ = 0.0;
    bool hasLast_ = false;
    std::int64_t now_ = 0;
    int step_ = 1;
};

}  // namespace hd
