#include "net/OscDecode.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <lo/lo.h>

#include "net/OscAddressSpace.h"

namespace hd {

const char* toString(OscReject reason) {
    switch (reason) {
        case OscReject::Malformed: return "malformed";
        case OscReject::WrongTypes: return "wrong type tags";
        case OscReject::UnknownAddress: return "unknown address";
        case OscReject::OutOfRange: return "out of range";
    }
    return "malformed";
}

namespace {

// Nested bundles are legal OSC; HandDrive never sends them, and a bound on depth keeps a crafted
// packet from recursing deeply.
constexpr int kMaxBundleDepth = 4;
constexpr std::size_t kMaxElements = 64;

using Fail = std::unexpected<OscError>;

Fail fail(OscReject r, std::string detail) { return Fail(OscError{r, std::move(detail)}); }

std::uint32_t readBigEndian32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

struct LoMessageOwner {
    lo_message m = nullptr;
    ~LoMessageOwner() {
        if (m) lo_message_free(m);
    }
};

bool finiteIn(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

/// The arguments of one message, checked against its address's type tags.
class Args {
public:
    explicit Args(lo_message m) : argv_(lo_message_get_argv(m)) {
        const char* t = lo_message_get_types(m);
        types_ = t ? t : "";
    }
    bool typesAre(std::string_view expected) const { return types_ == expected; }
    const std::string& types() const { return types_; }
    // liblo's argv points into the message's 4-byte aligned OSC data, but lo_arg is a union with
    // 8-byte members: reading a member through it is a misaligned access (UBSan says so), so the
    // bytes are copied out instead.
    float f(int i) const { return read<float>(i); }
    double d(int i) const { return read<double>(i); }
    std::int32_t i(int i) const { return read<std::int32_t>(i); }
    std::string_view s(int i) const { return reinterpret_cast<const char*>(argv_[i]); }

private:
    template <typename T>
    T read(int i) const {
        T v;
        std::memcpy(&v, static_cast<const void*>(argv_[i]), sizeof v);
        return v;
    }
    lo_arg** argv_;
    std::string types_;
};

struct Builder {
    DecodedPacket packet;
    std::array<bool, 3> partSeen{};
    bool faceSeen = false;
    bool frameSeen = false;
};

std::expected<void, OscError> wrongTypes(std::string_view path, std::string_view expected, const Args& a) {
    return fail(OscReject::WrongTypes, std::string(path) + " has type tags '" + a.types() + "', expected '" + std::string(expected) + "'");
}

std::expected<void, OscError> outOfRange(std::string_view path, const std::string& what) {
    return fail(OscReject::OutOfRange, std::string(path) + ": " + what);
}

std::expected<void, OscError> applyMessage(Builder& b, std::string_view path, const Args& a) {
    if (path == osc::kFrameAddress) {
        if (!a.typesAre(osc::kFrameTypes)) return wrongTypes(path, osc::kFrameTypes, a);
        if (b.frameSeen) return fail(OscReject::Malformed, "two /handdrive/frame messages in one packet");
        const auto side = static_cast<std::int32_t>(osc::kMaxImageSidePx);
        if (a.i(0) < 0 || a.i(1) < 0) return outOfRange(path, "negative sequence or frame index");
        if (!finiteIn(a.d(2), 0.0, osc::kMaxTimeS)) return outOfRange(path, "frame time not in 0..1e9 s");
        if (a.i(3) < 0 || a.i(3) > side || a.i(4) < 0 || a.i(4) > side) return outOfRange(path, "image size not in 0..16384 px");
        b.frameSeen = true;
        b.packet.sequence = static_cast<std::uint32_t>(a.i(0));
        if (!b.packet.motion) b.packet.motion.emplace();
        MotionFrame& m = *b.packet.motion;
        m.frameIndex = a.i(1);
        m.timeS = a.d(2);
        b.packet.imageWidth = a.i(3);
        b.packet.imageHeight = a.i(4);
        return {};
    }
    if (path == osc::kPartAddress) {
        if (!a.typesAre(osc::kPartTypes)) return wrongTypes(path, osc::kPartTypes, a);
        const auto part = parsePartId(a.s(0));
        const auto state = parseTrackState(a.s(1));
        const auto shape = parseHandShape(a.s(2));
        if (!part || !state || !shape) return outOfRange(path, "unknown part, state or shape name");
        for (int k = 3; k <= 4; ++k)
            if (!finiteIn(a.f(k), osc::kMinNormalised, osc::kMaxNormalised)) return outOfRange(path, "normalised position not in -1..2");
        for (int k = 5; k <= 6; ++k)
            if (!finiteIn(a.f(k), -osc::kMaxAbsPx, osc::kMaxAbsPx)) return outOfRange(path, "pixel position not finite or too large");
        if (!finiteIn(a.f(7), 0.0, osc::kMaxAbsPx)) return outOfRange(path, "radius not in 0..65536 px");
        if (!finiteIn(a.f(8), 0.0, osc::kMaxZ)) return outOfRange(path, "z not in 0..100");
        if (!finiteIn(a.f(9), 0.0, 1.0)) return outOfRange(path, "confidence not in 0..1");
        auto& seen = b.partSeen[static_cast<std::size_t>(*part)];
        if (seen) return fail(OscReject::Malformed, "the same part twice in one packet");
        seen = true;
        PartEstimate e;
        e.part = *part;
        e.state = *state;
        e.shape = *shape;
        e.x = a.f(5);
        e.y = a.f(6);
        e.radius = a.f(7);
        e.z = a.f(8);
        e.confidence = a.f(9);
        // Parts may come before /handdrive/frame in a bundle; they are placed once it is known.
        if (!b.packet.motion) b.packet.motion.emplace();
        const float roll = (*b.packet.motion)[*part].rollDeg;
        (*b.packet.motion)[*part] = e;
        (*b.packet.motion)[*part].rollDeg = roll;
        return {};
    }
    if (path == osc::kFaceAddress) {
        if (!a.typesAre(osc::kFaceTypes)) return wrongTypes(path, osc::kFaceTypes, a);
        if (!finiteIn(a.f(0), -osc::kMaxAbsRollDeg, osc::kMaxAbsRollDeg)) return outOfRange(path, "roll not in -360..360 degrees");
        if (b.faceSeen) return fail(OscReject::Malformed, "two /handdrive/face messages in one packet");
        b.faceSeen = true;
        if (!b.packet.motion) b.packet.motion.emplace();
        (*b.packet.motion)[PartId::Face].rollDeg = a.f(0);
        return {};
    }
    if (path == osc::kControlsAddress) {
        if (!a.typesAre(osc::kControlsTypes)) return wrongTypes(path, osc::kControlsTypes, a);
        if (b.packet.controls) return fail(OscReject::Malformed, "two /handdrive/controls messages in one packet");
        const auto zone = parsePedalZone(a.s(1));
        if (!zone) return outOfRange(path, "zone '" + std::string(a.s(1)) + "' is not forward, neutral, brake, reverse or none");
        if (!finiteIn(a.f(0), -1.0, 1.0)) return outOfRange(path, "steer not in -1..1");
        if (!finiteIn(a.f(2), 0.0, 1.0)) return outOfRange(path, "throttle not in 0..1");
        if (!finiteIn(a.f(3), 0.0, 1.0)) return outOfRange(path, "brake not in 0..1");
        Controls c;
        c.steer = a.f(0);
        c.zone = *zone;
        c.throttle = a.f(2);
        c.brake = a.f(3);
        b.packet.controls = c;
        return {};
    }
    if (path == osc::kCarAddress) {
        if (!a.typesAre(osc::kCarTypes)) return wrongTypes(path, osc::kCarTypes, a);
        if (b.packet.car) return fail(OscReject::Malformed, "two /handdrive/car messages in one packet");
        if (!finiteIn(a.d(0), 0.0, osc::kMaxTimeS)) return outOfRange(path, "time not in 0..1e9 s");
        for (int k = 1; k <= 3; ++k)
            if (!finiteIn(a.f(k), -osc::kMaxAbsWorldM, osc::kMaxAbsWorldM)) return outOfRange(path, "position not finite or too far");
        if (!finiteIn(a.f(4), -osc::kMaxAbsYawRad, osc::kMaxAbsYawRad)) return outOfRange(path, "yaw not finite or too large");
        if (!finiteIn(a.f(5), -osc::kMaxAbsSpeedMps, osc::kMaxAbsSpeedMps)) return outOfRange(path, "speed not finite or too large");
        if (a.i(6) < 0) return outOfRange(path, "negative lap");
        b.packet.car = OscCarState{a.d(0), a.f(1), a.f(2), a.f(3), a.f(4), a.f(5), a.i(6)};
        return {};
    }
    if (path == osc::kShapeAddress) {
        if (!a.typesAre(osc::kShapeTypes)) return wrongTypes(path, osc::kShapeTypes, a);
        const auto hand = parsePartId(a.s(0));
        if (!hand || *hand == PartId::Face) return outOfRange(path, "hand is not right_hand or left_hand");
        if (a.s(1) != "press" && a.s(1) != "release") return outOfRange(path, "event is not press or release");
        if (a.i(2) < 0) return outOfRange(path, "negative sequence");
        if (b.packet.shapes.size() >= kMaxElements) return fail(OscReject::Malformed, "too many shape events");
        b.packet.shapes.push_back(OscShapeEvent{*hand, a.s(1) == "press", a.i(2)});
        return {};
    }
    return fail(OscReject::UnknownAddress, "unknown address '" + std::string(path) + "'");
}

std::expected<void, OscError> decodeMessage(Builder& b, const std::uint8_t* data, std::size_t size) {
    // liblo parses a mutable copy (its signature is not const; it byte-swaps in its own buffer, but
    // the caller's bytes are not ours to lend).
    std::vector<std::uint8_t> copy(data, data + size);
    int result = 0;
    LoMessageOwner owner{lo_message_deserialise(copy.data(), copy.size(), &result)};
    if (!owner.m) return fail(OscReject::Malformed, "a message liblo cannot parse (error " + std::to_string(result) + ")");
    // liblo checked that the address is a terminated, padded string inside the buffer.
    const std::string_view path(reinterpret_cast<const char*>(copy.data()), strnlen(reinterpret_cast<const char*>(copy.data()), copy.size()));
    return applyMessage(b, path, Args(owner.m));
}

std::expected<void, OscError> decodeElement(Builder& b, const std::uint8_t* data, std::size_t size, int depth, std::size_t& elements);

std::expected<void, OscError> decodeBundle(Builder& b, const std::uint8_t* data, std::size_t size, int depth, std::size_t& elements) {
    static constexpr char kTag[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', '\0'};
    if (size < 16 || std::memcmp(data, kTag, 8) != 0) return fail(OscReject::Malformed, "not a bundle");
    if (depth > kMaxBundleDepth) return fail(OscReject::Malformed, "bundles nested too deep");
    if (depth == 0) {
        b.packet.bundle = true;
        b.packet.timeTagS = static_cast<double>(readBigEndian32(data + 8)) + std::ldexp(static_cast<double>(readBigEndian32(data + 12)), -32);
    }
    std::size_t at = 16;
    while (at < size) {
        if (size - at < 4) return fail(OscReject::Malformed, "a bundle element's size is cut off");
        const std::uint32_t n = readBigEndian32(data + at);
        at += 4;
        if (n == 0 || n % 4 != 0 || n > size - at) return fail(OscReject::Malformed, "a bundle element's size does not fit the packet");
        if (auto r = decodeElement(b, data + at, n, depth + 1, elements); !r) return r;
        at += n;
    }
    return {};
}

std::expected<void, OscError> decodeElement(Builder& b, const std::uint8_t* data, std::size_t size, int depth, std::size_t& elements) {
    if (++elements > kMaxElements) return fail(OscReject::Malformed, "more than 64 elements");
    if (size == 0 || size % 4 != 0) return fail(OscReject::Malformed, "size not a positive multiple of 4");
    if (data[0] == '#') return decodeBundle(b, data, size, depth, elements);
    if (data[0] == '/') return decodeMessage(b, data, size);
    return fail(OscReject::Malformed, "neither a message nor a bundle");
}

}  // namespace

std::expected<DecodedPacket, OscError> decodeOscPacket(const void* data, std::size_t size) {
    try {
        if (!data || size == 0) return fail(OscReject::Malformed, "empty packet");
        Builder b;
        std::size_t elements = 0;
        if (auto r = decodeElement(b, static_cast<const std::uint8_t*>(data), size, 0, elements); !r) return std::unexpected(r.error());
        const bool anyPart = b.partSeen[0] || b.partSeen[1] || b.partSeen[2] || b.faceSeen;
        if (anyPart && !b.frameSeen) return fail(OscReject::Malformed, "parts without a /handdrive/frame message");
        if (b.frameSeen && !(b.partSeen[0] && b.partSeen[1] && b.partSeen[2]))
            return fail(OscReject::Malformed, "a /handdrive/frame without its three /handdrive/part messages");
        return std::move(b.packet);
    } catch (...) {
        // Only allocation can throw here.
        return fail(OscReject::Malformed, "out of memory while decoding");
    }
}

}  // namespace hd
