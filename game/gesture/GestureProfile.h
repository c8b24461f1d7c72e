#pragma once
// GestureProfile: what a calibration learned about one player: where their wheel is, how far they
// turn it, and where their pedal zones lie, all in body units (BodyFrame.h), so the profile holds
// when they sit nearer or farther. Stored as versioned JSON:
//
// {"format": "handdrive-gesture-profile", "version": 1,
//  "wheel": {"hub": [0.0, 3.9], "radius": 1.4, "rest_deg": 0.0, "full_left_deg": 110, "full_right_deg": 115},
//  "pedals": {"borders": [3.1, 4.3, 5.1], "forward_full_depth": 0.8}}
//
// Loading validates every field. A corrupt profile, or one of another version, is reported in one
// line; the caller then uses the defaults and the bad file is moved aside (kept, never
// overwritten), so the next calibration can write a fresh one.

#include <array>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "gesture/GestureControls.h"

namespace hd {

inline constexpr int kGestureProfileVersion = 1;

struct GestureProfile {
    WheelGeometry wheel;
    std::array<float, 3> zoneBordersFaceRadii{3.06f, 4.27f, 5.13f};
    float forwardFullDepthFaceRadii = 0.74f;

    /// The profile applied over `settings` (wheel geometry and zone borders replaced).
    GestureSettings applyTo(GestureSettings settings) const;
    bool operator==(const GestureProfile&) const = default;
};

/// JSON text of a profile (stable field order, 4 decimals).
std::string serializeProfile(const GestureProfile& profile);
/// Parses and validates; the error names `source`, the field and what was expected.
std::expected<GestureProfile, std::string> parseProfile(std::string_view json, std::string_view source);

/// $XDG_CONFIG_HOME/handdrive/profile.json, else $HOME/.config/handdrive/profile.json, else
/// ./handdrive-profile.json.
std::filesystem::path defaultProfilePath();

/// Writes the profile (creating the folder). One-line error.
std::expected<void, std::string> saveProfile(const GestureProfile& profile, const std::filesystem::path& file);

/// The outcome of looking for a profile at start-up.
struct ProfileLoad {
    std::optional<GestureProfile> profile;  ///< none: use the defaults from the body
    std::string message;                    ///< one line for the user; empty when a good profile was loaded or none exists
};
/// Loads `file` if it exists. A bad one is renamed to `<file>.bad` (or `.bad.1`, `.bad.2`, ...,
/// never overwriting an earlier one) and reported; the defaults are used.
ProfileLoad loadProfileOrDefaults(const std::filesystem::path& file);

}  // namespace hd
