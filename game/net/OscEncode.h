#pragma once
// OscEncode: HandDrive data to OSC (liblo does the packing). Pure: no socket, no clock.

#include <cstdint>
#include <memory>
#include <vector>

#include <lo/lo.h>

#include "net/OscPacket.h"

namespace hd {

struct LoBundleFree {
    void operator()(lo_bundle b) const { lo_bundle_free_recursive(b); }
};
struct LoMessageFree {
    void operator()(lo_message m) const { lo_message_free(m); }
};
using LoBundle = std::unique_ptr<std::remove_pointer_t<lo_bundle>, LoBundleFree>;
using LoMessage = std::unique_ptr<std::remove_pointer_t<lo_message>, LoMessageFree>;

/// Seconds (>= 0) as an OSC time tag: whole seconds and a 2^-32 fraction.
lo_timetag toTimetag(double seconds);
double fromTimetag(lo_timetag tag);

/// The frame's bundle: /handdrive/frame, three /handdrive/part, /handdrive/face, and
/// /handdrive/controls and /handdrive/car when the frame has them; time tag = motion.timeS.
/// Null only if liblo runs out of memory.
LoBundle encodeFrameBundle(const OscFrame& frame);
/// /handdrive/controls fsff (what `oscsend` sends to drive the car).
LoMessage encodeControlsMessage(const Controls& controls);
/// /handdrive/shape ssi.
LoMessage encodeShapeMessage(const OscShapeEvent& event);

/// The bytes on the wire (empty on failure).
std::vector<std::uint8_t> serialise(lo_bundle bundle);
std::vector<std::uint8_t> serialise(lo_message message, const char* path);

}  // namespace hd
