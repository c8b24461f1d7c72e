#include "tracker/MotionFrame.h"

namespace hd {

namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> parseByName(std::string_view name, const std::array<Enum, N>& all) {
    for (Enum e : all)
        if (toString(e) == name) return e;
    return std::nullopt;
}

}  // namespace

std::string_view toString(PartId part) {
    switch (part) {
        case PartId::RightHand: return "right_hand";
        case PartId::LeftHand: return "left_hand";
        case PartId::Face: return "face";
    }
    return "?";
}

std::string_view toString(TrackState state) {
    switch (state) {
        case TrackState::Lost: return "lost";
        case TrackState::Tracking: return "tracking";
        case TrackState::Occluded: return "occluded";
    }
    return "?";
}

std::string_view toString(HandShape shape) {
    switch (shape) {
        case HandShape::Unknown: return "unknown";
        case HandShape::Open: return "open";
        case HandShape::Fist: return "fist";
    }
    return "?";
}

std::optional<PartId> parsePartId(std::string_view name) { return parseByName(name, kAllParts); }

std::optional<TrackState> parseTrackState(std::string_view name) {
    return parseByName(name, std::array{TrackState::Lost, TrackState::Tracking, TrackState::Occluded});
}

std::optional<HandShape> parseHandShape(std::string_view name) {
    return parseByName(name, std::array{HandShape::Unknown, HandShape::Open, HandShape::Fist});
}

}  // namespace hd
