#pragma once
// LapTimer: start/finish line, ordered checkpoints, lap and best-lap times. Pure: it is fed the car's
// arc-length progress along the lap each tick and knows nothing of physics.

#include <cstddef>
#include <optional>
#include <vector>

namespace hd {

class LapTimer {
public:
    /// lengthM: lap length, m (> 0). checkpointsM: arc lengths of the checkpoints in driving order, each in
    /// (0, lengthM), increasing. The start/finish line is at s = 0.
    LapTimer(double lengthM, std::vector<double> checkpointsM);

    /// Feeds the progress at simulated time timeS (s) and arc length sM (m, [0, length)). The first
    /// call only records the position. A forward crossing of the start/finish line starts lap 1; later
    /// crossings complete a lap if every checkpoint was passed in order since the last one. Moves of
    /// more than a quarter lap in one call (a reset, a teleport) are not counted as crossings.
    void update(double timeS, double sM);

    /// Lap in progress: 0 before the first crossing of the start/finish line, then 1, 2, ...
    int lap() const { return lap_; }
    /// Time since the current lap started, s (0 during lap 0).
    double lapTime(double nowS) const { return lap_ > 0 ? nowS - lapStartS_ : 0.0; }
    /// Completed lap times in order, s.
    const std::vector<double>& lapTimes() const { return lapTimes_; }
    /// Fastest completed lap, s; std::nullopt before the first one.
    std::optional<double> bestLap() const;
    /// Index of the next checkpoint to pass (== checkpoint count when only the line remains).
    std::size_t nextCheckpoint() const { return next_; }
    /// True if the last crossing of the line did not count because a checkpoint was missed.
    bool lastLapInvalid() const { return lastInvalid_; }

private:
    bool crossed(double fromS, double delta, double lineS) const;

    double length_;
    std::vector<double> checkpoints_;
    std::optional<double> prevS_;
    int lap_ = 0;
    double lapStartS_ = 0.0;
    std::size_t next_ = 0;
    std::vector<double> lapTimes_;
    bool lastInvalid_ = false;
};

}  // namespace hd
