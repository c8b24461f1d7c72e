#pragma once
// OscDecode: one received UDP payload to HandDrive data, or the reason it is ignored.
//
// Pure and total: any bytes in, never throws, never reads outside [data, data + size). A packet is
// accepted whole or not at all: one bad element (malformed, wrong type tags, unknown address,
// NaN/inf or out-of-range value) rejects the packet, so nothing half-checked reaches the game.
// liblo parses each message (lo_message_deserialise); the bundle framing around the messages is
// checked here, because liblo 0.31 has no public bundle parser.

#include <cstddef>
#include <expected>

#include "net/OscPacket.h"

namespace hd {

std::expected<DecodedPacket, OscError> decodeOscPacket(const void* data, std::size_t size);

}  // namespace hd
