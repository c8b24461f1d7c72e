#pragma once
// OscPacket: what one HandDrive OSC packet carries (OscAddressSpace.h), as plain data: the
// sending side fills OscFrame, the receiving side gets a DecodedPacket from decodeOscPacket.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/Controls.h"
#include "tracker/MotionFrame.h"

namespace hd {

/// The car's state as sent on /handdrive/car. World frame of game/sim/CarState.h: metres, +Y up.
struct OscCarState {
    double timeS = 0.0;     ///< simulated time, s
    float x = 0.0f, y = 0.0f, z = 0.0f;  ///< chassis centre, world frame, m
    float yawRad = 0.0f;    ///< heading, rad (yaw 0 faces +Z, +pi/2 faces +X)
    float speedMps = 0.0f;  ///< signed forward speed, m/s
    int lap = 0;            ///< completed laps
    bool operator==(const OscCarState&) const = default;
};

/// A hand-shape press or release (/handdrive/shape).
struct OscShapeEvent {
    PartId hand = PartId::RightHand;  ///< RightHand or LeftHand
    bool press = true;                ///< true: the hand closed (fist); false: it opened
    std::int32_t sequence = 0;        ///< seq of the frame it happened in
    bool operator==(const OscShapeEvent&) const = default;
};

/// One tracked frame's worth of data to send (one bundle).
struct OscFrame {
    std::uint32_t sequence = 0;     ///< counts up by one per frame from the sender's start (wraps at 2^31)
    MotionFrame motion;             ///< its timeS is the bundle's time tag
    int imageWidth = 0, imageHeight = 0;  ///< pixels, for the normalised coordinates
    std::optional<Controls> controls;     ///< the game's driving controls, when a game runs
    std::optional<OscCarState> car;       ///< the car, when a game runs
};

/// Why a packet was ignored.
enum class OscReject : std::uint8_t {
    Malformed,       ///< not OSC, truncated, a bad bundle, an element that does not parse
    WrongTypes,      ///< a known address with other type tags
    UnknownAddress,  ///< an address not in the address space
    OutOfRange,      ///< NaN, infinite or out-of-range value, unknown name (zone, part, state)
};

/// "malformed", "wrong type tags", "unknown address", "out of range".
const char* toString(OscReject reason);

struct OscError {
    OscReject reason = OscReject::Malformed;
    std::string detail;  ///< one line: which element, what was expected
};

/// One accepted packet. Fields absent from the packet are empty.
struct DecodedPacket {
    bool bundle = false;                  ///< a bundle (else a lone message)
    double timeTagS = 0.0;                ///< a bundle's time tag, s (NTP seconds + fraction); 0 for a lone message
    std::optional<std::uint32_t> sequence;  ///< from /handdrive/frame
    std::optional<MotionFrame> motion;    ///< /handdrive/frame with its parts and face roll
    int imageWidth = 0, imageHeight = 0;  ///< from /handdrive/frame
    std::optional<Controls> controls;
    std::optional<OscCarState> car;
    std::vector<OscShapeEvent> shapes;
};

}  // namespace hd
