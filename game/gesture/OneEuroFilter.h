#pragma once
// OneEuroFilter: the 1€ filter of Casiez, Roussel and Vogel (CHI 2012), a low-pass filter whose
// cut-off rises with the signal's speed. At rest it removes the tracker's jitter (low cut-off);
// while the hand moves it follows with little lag (high cut-off). Pure; time is pushed in.

namespace hd {

struct OneEuroSettings {
    float minCutoffHz = 1.0f;        ///< cut-off at rest, Hz: lower = less jitter, more lag when slow
    float beta = 1.5f;               ///< cut-off added per unit/s of speed, Hz per (unit/s): higher = less lag when fast
    float derivativeCutoffHz = 1.0f; ///< cut-off of the speed estimate itself, Hz
};

class OneEuroFilter {
public:
    explicit OneEuroFilter(OneEuroSettings settings = {}) : settings_(settings) {}

    /// Filters sample `x` taken `dtS` seconds after the previous one. The first sample after
    /// construction or reset() is returned unchanged. A non-positive or non-finite dtS returns the
    /// last output (a repeated timestamp carries no new information).
    float filter(float x, double dtS);
    void reset() { primed_ = false; }
    bool primed() const { return primed_; }
    float value() const { return x_; }

    /// Smoothing factor of an exponential low-pass of cut-off `cutoffHz` for a step of `dtS`.
    static float alpha(float cutoffHz, double dtS);

private:
    OneEuroSettings settings_;
    bool primed_ = false;
    float x_ = 0.0f;   ///< last output
    float dx_ = 0.0f;  ///< last filtered speed, units/s
};

}  // namespace hd
