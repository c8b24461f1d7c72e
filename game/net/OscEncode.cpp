#include "net/OscEncode.h"

#include <cmath>
#include <string>

#include "net/OscAddressSpace.h"

namespace hd {

lo_timetag toTimetag(double seconds) {
    if (!(seconds > 0.0)) return lo_timetag{0, 0};
    if (seconds > osc::kMaxTimeS) seconds = osc::kMaxTimeS;
    const double whole = std::floor(seconds);
    const double frac = std::ldexp(seconds - whole, 32);
    return lo_timetag{static_cast<std::uint32_t>(whole), static_cast<std::uint32_t>(std::min(frac, 4294967295.0))};
}

double fromTimetag(lo_timetag tag) { return static_cast<double>(tag.sec) + std::ldexp(static_cast<double>(tag.frac), -32); }

namespace {

// Normalised image coordinate; 0 when the image size is unknown.
float normalised(float px, int side) { return side > 0 ? px / static_cast<float>(side) : 0.0f; }

lo_message partMessage(const PartEstimate& p, int width, int height) {
    lo_message m = lo_message_new();
    if (!m) return nullptr;
    lo_message_add_string(m, std::string(toString(p.part)).c_str());
    lo_message_add_string(m, std::string(toString(p.state)).c_str());
    lo_message_add_string(m, std::string(toString(p.shape)).c_str());
    lo_message_add_float(m, normalised(p.x, width));
    lo_message_add_float(m, normalised(p.y, height));
    lo_message_add_float(m, p.x);
    lo_message_add_float(m, p.y);
    lo_message_add_float(m, p.radius);
    lo_message_add_float(m, p.z);
    lo_message_add_float(m, p.confidence);
    return m;
}

// Takes `m`: liblo 0.31's bundle takes the caller's reference (lo_bundle_free_recursive frees its
// messages) and copies the path.
bool add(lo_bundle b, std::string_view path, lo_message m) {
    if (!m) return false;
    if (lo_bundle_add_message(b, std::string(path).c_str(), m) != 0) {
        lo_message_free(m);
        return false;
    }
    return true;
}

}  // namespace

LoMessage encodeControlsMessage(const Controls& controls) {
    const Controls c = sanitized(controls);
    LoMessage m(lo_message_new());
    if (!m) return m;
    lo_message_add_float(m.get(), c.steer);
    lo_message_add_string(m.get(), std::string(toString(c.zone == PedalZone::None && c.reverse ? PedalZone::Reverse : c.zone)).c_str());
    lo_message_add_float(m.get(), c.throttle);
    lo_message_add_float(m.get(), c.brake);
    return m;
}

LoMessage encodeShapeMessage(const OscShapeEvent& e) {
    LoMessage m(lo_message_new());
    if (!m) return m;
    lo_message_add_string(m.get(), std::string(toString(e.hand)).c_str());
    lo_message_add_string(m.get(), e.press ? "press" : "release");
    lo_message_add_int32(m.get(), e.sequence);
    return m;
}

LoBundle encodeFrameBundle(const OscFrame& f) {
    LoBundle b(lo_bundle_new(toTimetag(f.motion.timeS)));
    if (!b) return b;
    lo_message frame = lo_message_new();
    if (frame) {
        lo_message_add_int32(frame, static_cast<std::int32_t>(f.sequence & 0x7fffffffu));
        lo_message_add_int32(frame, static_cast<std::int32_t>(std::min<std::int64_t>(f.motion.frameIndex, 0x7fffffff)));
        lo_message_add_double(frame, f.motion.timeS);
        lo_message_add_int32(frame, f.imageWidth);
        lo_message_add_int32(frame, f.imageHeight);
    }
    bool ok = add(b.get(), osc::kFrameAddress, frame);
    for (const PartEstimate& p : f.motion.parts) ok = ok && add(b.get(), osc::kPartAddress, partMessage(p, f.imageWidth, f.imageHeight));
    if (ok) {
        lo_message face = lo_message_new();
        if (face) lo_message_add_float(face, f.motion[PartId::Face].rollDeg);
        ok = add(b.get(), osc::kFaceAddress, face);
    }
    if (ok && f.controls) ok = add(b.get(), osc::kControlsAddress, encodeControlsMessage(*f.controls).release());
    if (ok && f.car) {
        lo_message car = lo_message_new();
        if (car) {
            lo_message_add_double(car, f.car->timeS);
            lo_message_add_float(car, f.car->x);
            lo_message_add_float(car, f.car->y);
            lo_message_add_float(car, f.car->z);
            lo_message_add_float(car, f.car->yawRad);
            lo_message_add_float(car, f.car->speedMps);
            lo_message_add_int32(car, f.car->lap);
        }
        ok = add(b.get(), osc::kCarAddress, car);
    }
    if (!ok) b.reset();
    return b;
}

std::vector<std::uint8_t> serialise(lo_bundle bundle) {
    std::vector<std::uint8_t> out;
    if (!bundle) return out;
    out.resize(lo_bundle_length(bundle));
    size_t size = out.size();
    if (!lo_bundle_serialise(bundle, out.data(), &size)) return {};
    out.resize(size);
    return out;
}

std::vector<std::uint8_t> serialise(lo_message message, const char* path) {
    std::vector<std::uint8_t> out;
    if (!message) return out;
    out.resize(lo_message_length(message, path));
    size_t size = out.size();
    if (!lo_message_serialise(message, path, out.data(), &size)) return {};
    out.resize(size);
    return out;
}

}  // namespace hd
