#pragma once
// MotionRecorder: writes a motion recording (MotionRecording.h, MOTION_RECORDING.md) while a drive
// runs: `--record-motion FILE` on `drive` and `play`. Every call comes from the thread that steps the
// simulation (the main thread of a deterministic drive, the simulation thread of a live one), so the
// recorder needs no lock; finish() is called once that thread has stopped.
//
// Controls are written when they change, and at least once a simulated second, so a file cut short
// still replays up to its last second.

#include <cstdint>
#include <expected>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "app/MotionRecording.h"

namespace hd {

class MotionRecorder {
public:
    /// Creates (truncates) the file and writes the header; the error is one line naming the file.
    static std::expected<std::unique_ptr<MotionRecorder>, std::string> open(const std::filesystem::path& file,
                                                                            const MotionRecordingHeader& header);

    /// A motion frame taken with the simulation at `tick` (ticks stepped so far).
    void motion(std::uint64_t tick, const MotionFrame& frame);
    /// The controls about to be stepped at `tick`; written sanitized (what the simulation applies).
    void controls(std::uint64_t tick, const Controls& controls);
    /// The car is put back on the track before `tick`'s step.
    void reset(std::uint64_t tick);
    /// Writes the end record (`ticks` stepped in all) and closes the file; the error is one line.
    std::expected<void, std::string> finish(std::uint64_t ticks);

    const std::filesystem::path& path() const { return path_; }
    std::uint64_t motionRecords() const { return motion_; }
    std::uint64_t controlsRecords() const { return controls_; }

private:
    MotionRecorder() = default;

    std::filesystem::path path_;
    std::ofstream out_;
    std::uint64_t keyframeTicks_ = 240;
    std::uint64_t motion_ = 0, controls_ = 0;
    std::uint64_t lastControlsTick_ = 0;
    bool haveControls_ = false;
    Controls last_;
    bool finished_ = false;
};

}  // namespace hd
