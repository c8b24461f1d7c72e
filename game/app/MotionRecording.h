#pragma once
// MotionRecording: what `--record-motion FILE` writes and `handdrive replay FILE` plays, as pure
// text functions (no files, no clock) so the parser can be unit-tested and fuzzed
// (tests/fuzz/motion_recording). The format is described in full in MOTION_RECORDING.md beside this
// header; in short, one record per line, comma-separated, the first field naming the record:
//
//   handdrive-motion-recording,1                      magic and format version (line 1)
//   header,KEY,VALUE                                  track, car, tick_hz, pipeline_delay_s, input, mode, command
//   motion,TICK,FRAME,TIME_S,<8 fields x 3 parts>     a motion frame the drive took at simulation tick TICK
//   controls,TICK,STEER,THROTTLE,BRAKE,REVERSE,ZONE   the Controls stepped from tick TICK on
//   reset,TICK                                        the car was put back on the track before tick TICK
//   end,TICKS,MOTION_RECORDS,CONTROLS_RECORDS         the drive ended after TICKS ticks
//
// Replaying the controls by tick is what makes a replay byte-identical to the live run: the
// simulation is deterministic in its Controls stream, and floats are written in their shortest
// round-trip form. The motion frames are kept for the tracking views and later consumers.
//
// A damaged or truncated file parses up to the damage: everything before the bad line is kept, and
// `damage` says where and why, so a replay plays that far and then says where it stopped.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/Controls.h"
#include "tracker/MotionFrame.h"

namespace hd {

inline constexpr std::string_view kMotionRecordingMagic = "handdrive-motion-recording";
inline constexpr int kMotionRecordingVersion = 1;

/// What a replay needs to rebuild the drive, and what the recording came from (informational).
struct MotionRecordingHeader {
    std::string track = "default";   ///< track name (assets/tracks/<name>.json) or "flat"
    std::string car;                 ///< car settings file as given to --car; empty = built-in compact
    double tickRateHz = 240.0;       ///< physics ticks per simulated second, 60..1000
    std::optional<double> pipelineDelayS;  ///< deterministic drives: frame time to controls, s (0..1); none for live ones
    std::string input;               ///< the --input it was driven from ("demo", "camera", a video), informational
    std::string mode = "deterministic";    ///< "deterministic" (simulated time) or "live" (real time)
    std::string command;             ///< "drive" or "play", informational
};

/// The controls the simulation stepped from `tick` on (until the next record).
struct RecordedControls {
    std::uint64_t tick = 0;
    Controls controls;
};

/// A motion frame the drive took when the simulation was at `tick` (deterministic drives: the tick
/// its timestamp fell due; live ones: the tick that first applied its controls). Support rings are
/// not recorded.
struct RecordedMotion {
    std::uint64_t tick = 0;
    MotionFrame motion;
};

struct MotionRecording {
    MotionRecordingHeader header;
    std::vector<RecordedControls> controls;  ///< ticks non-decreasing
    std::vector<RecordedMotion> motion;      ///< ticks non-decreasing (frame times as the source gave them)
    std::vector<std::uint64_t> resets;       ///< ticks non-decreasing; a reset at T comes before tick T's step
    /// Ticks that can be replayed exactly: the end record's count, or, when the file is damaged or
    /// cut short, as far as the good records reach.
    std::uint64_t playableTicks = 0;
    bool complete = false;                   ///< the end record was read and agrees with the records
    /// Empty for a complete file, else "line N: what is wrong" (1-based line of the damage).
    std::string damage;
    int damageLine = 0;                      ///< 0 when complete
};

/// Parses a recording. Returns std::nullopt with `error` set ("NAME: line N: ...", one line) when
/// nothing can be played: an empty file, a wrong magic or version, a bad or incomplete header.
/// Damage after the header is not an error: the records before it come back, with `damage` set.
/// Every number is parsed strictly (no NaN or infinity, ranges checked), so nothing that parses
/// can hand the simulation a value `sanitized` would have to change.
std::optional<MotionRecording> parseMotionRecording(std::string_view text, std::string_view sourceName, std::string* error);

/// The one line a replay prints when it stopped at damage:
/// "NAME: line N: WHAT (stopped here, played X.XX s)".
std::string damageMessage(const MotionRecording& recording, std::string_view sourceName);

// ---- writing: each returns complete lines, newline included -----------------------------------

/// The magic line and the header records. Header values must not contain a newline.
std::string formatRecordingHeader(const MotionRecordingHeader& header);
std::string formatMotionRecord(std::uint64_t tick, const MotionFrame& motion);
std::string formatControlsRecord(std::uint64_t tick, const Controls& controls);
std::string formatResetRecord(std::uint64_t tick);
std::string formatEndRecord(std::uint64_t ticks, std::uint64_t motionRecords, std::uint64_t controlsRecords);

}  // namespace hd
