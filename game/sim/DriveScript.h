#pragma once
// DriveScript: a timeline of controls for headless scripted drives. Format: game/sim/DRIVE_SCRIPT.md.
//
//   [{"t": 0, "zone": "forward", "steer": 0}, {"t": 12, "zone": "brake"}]
//
// Each entry changes the controls from its time on; fields it leaves out keep their previous values.

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/Controls.h"

namespace hd {

struct DriveScriptEntry {
    double timeS = 0.0;  ///< when this entry takes effect, s (>= 0, strictly increasing)
    Controls controls;   ///< the full controls from then on (omitted fields carried over)
};

class DriveScript {
public:
    /// Reads and validates a script file. Errors are one line: "<file>: entry <i>: <what was expected>".
    static std::expected<DriveScript, std::string> load(const std::filesystem::path& file);
    /// Same, from text; `source` names it in error messages.
    static std::expected<DriveScript, std::string> parse(std::string_view text, std::string_view source);

    /// Controls in effect at simulated time timeS (s): those of the last entry with t <= timeS, or
    /// default Controls before the first entry.
    Controls at(double timeS) const;
    /// Time of the last entry, s.
    double lastEntryTime() const { return entries_.empty() ? 0.0 : entries_.back().timeS; }
    const std::vector<DriveScriptEntry>& entries() const { return entries_; }

private:
    std::vector<DriveScriptEntry> entries_;
};

}  // namespace hd
