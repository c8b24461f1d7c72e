#pragma once
// Controls: the one input boundary of the simulation.
//
// Every driver fills this struct: keyboard, gamepad, scripted drives, the autopilot, and later the
// hand-gesture pipeline, the network peer and replays. The simulation only ever reads it. Keep it
// plain data so it can be copied across threads, compared and serialised.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hd {

/// The paper's four pedal zones, picked by the height of the left hand.
/// `None` means the driver sets throttle/brake directly (keyboard, gamepad, autopilot).
enum class PedalZone : std::uint8_t {
    None,     ///< no zone: throttle, brake and reverse are used as given
    Forward,  ///< accelerate forwards
    Neutral,  ///< hold the current speed ("the car comes to keep its speed")
    Brake,    ///< slow down and stop
    Reverse,  ///< drive backwards, speed capped
};

/// Lower-case name used in scripts, telemetry and the HUD: "none", "forward", "neutral", "brake", "reverse".
std::string_view toString(PedalZone zone);
/// Parses the lower-case name; std::nullopt for anything else.
std::optional<PedalZone> parsePedalZone(std::string_view name);

struct Controls {
    float steer = 0.0f;     ///< steering wheel, -1 = full left lock .. +1 = full right lock
    float throttle = 0.0f;  ///< accelerator pedal, 0..1
    float brake = 0.0f;     ///< brake pedal, 0..1
    bool reverse = false;   ///< reverse gear selected (with zone None)
    PedalZone zone = PedalZone::None;  ///< if not None, overrides throttle/brake/reverse (see PedalZone)
    std::uint32_t tick = 0; ///< simulation tick this input is meant for (set by the producer, informational)

    void reset() { *this = Controls{}; }
    bool operator==(const Controls&) const = default;
};

/// Returns a copy that is safe to hand to the simulation: NaN/inf become 0 and every value is
/// clamped to its range. The simulation calls this itself; drivers may call it to display what
/// will actually be applied.
Controls sanitized(const Controls& controls);

/// True if every field is finite and in range (what `sanitized` would leave unchanged).
bool isValid(const Controls& controls);

/// One-line text form, stable across versions, for logs, replays and the network:
/// "tick=12 steer=-0.25 throttle=1 brake=0 reverse=0 zone=forward". Round-trips exactly
/// (floats are printed with enough digits).
std::string serialize(const Controls& controls);
/// Parses `serialize`'s output; std::nullopt with `error` set on malformed text.
std::optional<Controls> deserialize(std::string_view text, std::string* error = nullptr);

}  // namespace hd
