// The OSC address space's pure half: encoding a frame and decoding it back, every rejection of
// the decoder, the sequence filter and the network failsafe. No socket, no clock.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <lo/lo.h>

#include "net/HostPort.h"
#include "net/OscAddressSpace.h"
#include "net/OscDecode.h"
#include "net/OscEncode.h"
#include "net/RemoteControls.h"
#include "net/SequenceFilter.h"

namespace hd {
namespace {

OscFrame sampleFrame() {
    OscFrame f;
    f.sequence = 41;
    f.imageWidth = 640;
    f.imageHeight = 480;
    f.motion.frameIndex = 1234;
    f.motion.timeS = 41.125;
    for (PartId p : kAllParts) f.motion[p].part = p;
    auto& r = f.motion[PartId::RightHand];
    r = {PartId::RightHand, TrackState::Tracking, 320.0f, 240.0f, 30.0f, 1.25f, 0.9f, HandShape::Fist, 0.0f};
    auto& l = f.motion[PartId::LeftHand];
    l = {PartId::LeftHand, TrackState::Occluded, 480.0f, 360.0f, 28.0f, 0.75f, 0.5f, HandShape::Open, 0.0f};
    auto& face = f.motion[PartId::Face];
    face = {PartId::Face, TrackState::Lost, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, HandShape::Unknown, -12.5f};
    Controls c;
    c.steer = -0.25f;
    c.zone = PedalZone::Forward;
    c.throttle = 0.75f;
    c.brake = 0.0f;
    f.controls = c;
    f.car = OscCarState{12.5, 1.0f, 0.5f, -3.0f, 1.5f, 22.0f, 2};
    return f;
}


/// A lone message built with liblo's varargs form (lo_message_add_varargs needs LO_ARGS_END).
template <typename... A>
std::vector<std::uint8_t> message(const char* path, const char* types, A... args) {
    LoMessage m(lo_message_new());
    lo_message_add(m.get(), types, args...);
    return serialise(m.get(), path);
}

std::vector<std::uint8_t> bundleOf(const std::vector<std::vector<std::uint8_t>>& elements, lo_timetag tag = {0, 1}) {
    // Built by hand on purpose: the decoder must also judge bundles liblo would never write.
    std::vector<std::uint8_t> out = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0};
    auto be32 = [&](std::uint32_t v) {
        for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
    };
    be32(tag.sec);
    be32(tag.frac);
    for (const auto& e : elements) {
        be32(static_cast<std::uint32_t>(e.size()));
        out.insert(out.end(), e.begin(), e.end());
    }
    return out;
}

OscError rejectOf(const std::vector<std::uint8_t>& bytes) {
    auto r = decodeOscPacket(bytes.data(), bytes.size());
    EXPECT_FALSE(r.has_value());
    return r ? OscError{} : r.error();
}

TEST(HostPort, ParsesNamesNumbersAndIpv6) {
    auto a = parseHostPort("localhost:9000");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->host, "localhost");
    EXPECT_EQ(a->port, 9000);
    auto b = parseHostPort("[::1]:57120");
    ASSERT_TRUE(b);
    EXPECT_EQ(b->host, "::1");
    EXPECT_EQ(b->text(), "[::1]:57120");
    EXPECT_FALSE(parseHostPort("localhost"));
    EXPECT_FALSE(parseHostPort(":9000"));
    EXPECT_FALSE(parseHostPort("host:0"));
    EXPECT_FALSE(parseHostPort("host:70000"));
    EXPECT_FALSE(parseHostPort("::1:9000"));
    EXPECT_NE(parseHostPort("host:x").error().find("host:x"), std::string::npos);
}

TEST(OscCodec, FrameBundleRoundTrips) {
    const OscFrame f = sampleFrame();
    const auto bytes = serialise(encodeFrameBundle(f).get());
    ASSERT_FALSE(bytes.empty());
    auto d = decodeOscPacket(bytes.data(), bytes.size());
    ASSERT_TRUE(d) << d.error().detail;
    EXPECT_TRUE(d->bundle);
    EXPECT_DOUBLE_EQ(d->timeTagS, 41.125);
    ASSERT_TRUE(d->sequence);
    EXPECT_EQ(*d->sequence, 41u);
    EXPECT_EQ(d->imageWidth, 640);
    EXPECT_EQ(d->imageHeight, 480);
    ASSERT_TRUE(d->motion);
    EXPECT_EQ(d->motion->frameIndex, 1234);
    EXPECT_DOUBLE_EQ(d->motion->timeS, 41.125);
    for (PartId p : kAllParts) {
        const PartEstimate& a = f.motion[p];
        const PartEstimate& b = (*d->motion)[p];
        EXPECT_EQ(a.part, b.part);
        EXPECT_EQ(a.state, b.state);
        EXPECT_EQ(a.shape, b.shape);
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.radius, b.radius);
        EXPECT_EQ(a.z, b.z);
        EXPECT_EQ(a.confidence, b.confidence);
    }
    EXPECT_EQ((*d->motion)[PartId::Face].rollDeg, -12.5f);
    ASSERT_TRUE(d->controls);
    EXPECT_EQ(*d->controls, *f.controls);
    ASSERT_TRUE(d->car);
    EXPECT_EQ(*d->car, *f.car);
}

TEST(OscCodec, NormalisedCoordinatesAreOverTheImageSize) {
    const auto bytes = serialise(encodeFrameBundle(sampleFrame()).get());
    // Find the right hand's part message inside the bundle and read it with liblo.
    std::size_t at = 16;
    while (at < bytes.size()) {
        std::uint32_t n = 0;
        for (int k = 0; k < 4; ++k) n = (n << 8) | bytes[at + k];
        std::vector<std::uint8_t> el(bytes.begin() + static_cast<long>(at + 4), bytes.begin() + static_cast<long>(at + 4 + n));
        at += 4 + n;
        if (std::string(reinterpret_cast<const char*>(el.data())) != osc::kPartAddress) continue;
        int rc = 0;
        LoMessage m(lo_message_deserialise(el.data(), el.size(), &rc));
        ASSERT_TRUE(m);
        lo_arg** argv = lo_message_get_argv(m.get());
        if (std::string(reinterpret_cast<const char*>(argv[0])) != "right_hand") continue;
        // Copied out: liblo's arguments are 4-byte aligned, its lo_arg union wants 8.
        float x = 0.0f, y = 0.0f;
        std::memcpy(&x, static_cast<const void*>(argv[3]), sizeof x);
        std::memcpy(&y, static_cast<const void*>(argv[4]), sizeof y);
        EXPECT_FLOAT_EQ(x, 0.5f);
        EXPECT_FLOAT_EQ(y, 0.5f);
        return;
    }
    FAIL() << "no right_hand part in the bundle";
}

TEST(OscCodec, LoneControlsAndShapeMessagesDecode) {
    auto c = message("/handdrive/controls", "fsff", 0.3f, "forward", 0.0f, 0.0f);
    auto d = decodeOscPacket(c.data(), c.size());
    ASSERT_TRUE(d) << d.error().detail;
    EXPECT_FALSE(d->bundle);
    EXPECT_FALSE(d->sequence);
    ASSERT_TRUE(d->controls);
    EXPECT_FLOAT_EQ(d->controls->steer, 0.3f);
    EXPECT_EQ(d->controls->zone, PedalZone::Forward);

    const auto s = serialise(encodeShapeMessage({PartId::LeftHand, false, 7}).get(), "/handdrive/shape");
    auto e = decodeOscPacket(s.data(), s.size());
    ASSERT_TRUE(e);
    ASSERT_EQ(e->shapes.size(), 1u);
    EXPECT_EQ(e->shapes[0], (OscShapeEvent{PartId::LeftHand, false, 7}));
}

TEST(OscDecoder, RejectsMalformedPackets) {
    const auto good = serialise(encodeFrameBundle(sampleFrame()).get());
    EXPECT_EQ(rejectOf({}).reason, OscReject::Malformed);
    EXPECT_EQ(rejectOf({'h', 'e', 'l', 'l', 'o', 0, 0, 0}).reason, OscReject::Malformed);
    // Every truncation of a good bundle inside an element is rejected, never read past (a cut
    // between elements leaves a shorter bundle that is still valid OSC).
    std::vector<std::size_t> boundaries = {16};
    for (std::size_t at = 16; at + 4 <= good.size();) {
        at += 4 + ((std::size_t{good[at]} << 24) | (std::size_t{good[at + 1]} << 16) | (std::size_t{good[at + 2]} << 8) | good[at + 3]);
        boundaries.push_back(at);
    }
    for (std::size_t n = 1; n < good.size(); ++n) {
        std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
        auto r = decodeOscPacket(cut.data(), cut.size());
        const bool boundary = std::find(boundaries.begin(), boundaries.end(), n) != boundaries.end();
        if (!boundary) {
            EXPECT_FALSE(r) << "accepted a bundle cut to " << n << " bytes";
        }
    }
    // The cut just after the header is an empty bundle: valid, and carries nothing.
    auto empty = decodeOscPacket(good.data(), 16);
    ASSERT_TRUE(empty);
    EXPECT_FALSE(empty->motion || empty->controls || empty->car);
    // An element size pointing past the end.
    auto big = good;
    big[16] = 0x7f;
    EXPECT_EQ(rejectOf(big).reason, OscReject::Malformed);
    // A message whose type tag string is not terminated.
    std::vector<std::uint8_t> noTags = {'/', 'a', 0, 0, ',', 'f', 'f', 'f'};
    EXPECT_EQ(rejectOf(noTags).reason, OscReject::Malformed);
    // Parts without their frame message.
    auto part = message("/handdrive/part", "sssfffffff", "face", "lost", "unknown", 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f);
    EXPECT_EQ(rejectOf(part).reason, OscReject::Malformed);
    // A frame with one part missing.
    auto frame = message("/handdrive/frame", "iidii", 1, 1, 0.5, 640, 480);
    EXPECT_EQ(rejectOf(bundleOf({frame, part})).reason, OscReject::Malformed);
}

TEST(OscDecoder, RejectsWrongTypeTagsAndUnknownAddresses) {
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "ffff", 0.3f, 1.0f, 0.0f, 0.0f)).reason, OscReject::WrongTypes);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsf", 0.3f, "forward", 0.0f)).reason, OscReject::WrongTypes);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "dsff", 0.3, "forward", 0.0f, 0.0f)).reason, OscReject::WrongTypes);
    EXPECT_EQ(rejectOf(message("/handdrive/steer", "f", 0.3f)).reason, OscReject::UnknownAddress);
    // One bad element rejects the whole bundle: the good controls next to it are not applied.
    auto good = message("/handdrive/controls", "fsff", 0.3f, "forward", 0.0f, 0.0f);
    EXPECT_EQ(rejectOf(bundleOf({good, message("/nope", "i", 1)})).reason, OscReject::UnknownAddress);
}

TEST(OscDecoder, RejectsNanInfiniteAndOutOfRangeValues) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsff", nan, "forward", 0.0f, 0.0f)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsff", 0.0f, "forward", inf, 0.0f)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsff", 1.5f, "forward", 0.0f, 0.0f)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsff", 0.0f, "forward", 0.0f, -0.1f)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/controls", "fsff", 0.0f, "warp", 0.0f, 0.0f)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/car", "dfffffi", 1.0, 0.f, 0.f, nan, 0.f, 0.f, 0)).reason, OscReject::OutOfRange);
    EXPECT_EQ(rejectOf(message("/handdrive/shape", "ssi", "face", "press", 1)).reason, OscReject::OutOfRange);
    OscFrame f = sampleFrame();
    f.motion[PartId::LeftHand].confidence = 2.0f;
    EXPECT_EQ(rejectOf(serialise(encodeFrameBundle(f).get())).reason, OscReject::OutOfRange);
    f = sampleFrame();
    f.motion[PartId::Face].rollDeg = inf;
    EXPECT_EQ(rejectOf(serialise(encodeFrameBundle(f).get())).reason, OscReject::OutOfRange);
}

TEST(SequenceFilter, DropsDuplicatesAndOlderBundlesAndAllowsARestart) {
    SequenceFilter s(1.0);
    EXPECT_EQ(s.judge(5, 0.0), SequenceFilter::Verdict::New);
    EXPECT_EQ(s.judge(5, 0.01), SequenceFilter::Verdict::Duplicate);
    EXPECT_EQ(s.judge(4, 0.02), SequenceFilter::Verdict::OutOfOrder);
    EXPECT_EQ(s.judge(8, 0.03), SequenceFilter::Verdict::New);  // 6 and 7 lost
    EXPECT_EQ(s.judge(7, 0.04), SequenceFilter::Verdict::OutOfOrder);
    // The sender restarted after a quiet second.
    EXPECT_EQ(s.judge(0, 1.5), SequenceFilter::Verdict::New);
    // The 31-bit wrap is a step forward.
    SequenceFilter w;
    EXPECT_EQ(w.judge(0x7fffffffu, 0.0), SequenceFilter::Verdict::New);
    EXPECT_EQ(w.judge(0, 0.01), SequenceFilter::Verdict::New);
}

TEST(RemoteControls, SilenceGoesNeutralThenBrakesAndPacketsResumeControl) {
    RemoteControls r;  // silent after 0.25 s, braking 0.5 s later
    EXPECT_EQ(r.at(0.0).zone, PedalZone::Neutral);
    EXPECT_EQ(r.link(), RemoteControls::Link::Waiting);
    Controls c;
    c.steer = 0.5f;
    c.zone = PedalZone::Forward;
    r.received(c, 1.0);
    EXPECT_EQ(r.at(1.1), c);
    EXPECT_EQ(r.link(), RemoteControls::Link::Live);
    EXPECT_TRUE(r.status().empty());
    const Controls neutral = r.at(1.3);
    EXPECT_EQ(r.link(), RemoteControls::Link::Silent);
    EXPECT_EQ(neutral.zone, PedalZone::Neutral);
    EXPECT_LT(neutral.steer, 0.5f);
    EXPECT_NE(r.status().find("neutral"), std::string::npos);
    const Controls brake = r.at(1.8);
    EXPECT_EQ(r.link(), RemoteControls::Link::Braking);
    EXPECT_EQ(brake.zone, PedalZone::Brake);
    EXPECT_EQ(brake.steer, 0.0f);
    EXPECT_NE(r.status().find("braking"), std::string::npos);
    r.received(c, 5.0);
    EXPECT_EQ(r.at(5.01), c);
    EXPECT_EQ(r.link(), RemoteControls::Link::Live);
}

}  // namespace
}  // namespace hd
