#pragma once
// MotionFrame: what the tracker says about one video frame. Plain, timestamped data: it crosses
// from the tracking thread to the simulation, the visualisation and the network unchanged.
//
// "Right hand" is always the person's own right hand, whatever the camera mirroring: in an
// unmirrored camera image it appears on the left half of the picture.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace hd {

enum class PartId : std::uint8_t { RightHand, LeftHand, Face };
inline constexpr std::array<PartId, 3> kAllParts = {PartId::RightHand, PartId::LeftHand, PartId::Face};

enum class TrackState : std::uint8_t {
    Lost,      ///< no estimate; the part is being searched for
    Tracking,  ///< measured in this frame
    Occluded,  ///< hidden (behind the other hand, an arm or the face); position is predicted
};

enum class HandShape : std::uint8_t { Unknown, Open, Fist };

/// Names as written in the CSV: "right_hand", "left_hand", "face"; "tracking", "occluded", "lost";
/// "open", "fist", "unknown".
std::string_view toString(PartId part);
std::string_view toString(TrackState state);
std::string_view toString(HandShape shape);
std::optional<PartId> parsePartId(std::string_view name);
std::optional<TrackState> parseTrackState(std::string_view name);
std::optional<HandShape> parseHandShape(std::string_view name);

/// A support-track ring of the chain model (paper, Eq. 4), image frame, pixels.
struct SupportRing {
    float x = 0.0f;
    float y = 0.0f;
    float radius = 0.0f;
};

struct PartEstimate {
    PartId part = PartId::RightHand;
    TrackState state = TrackState::Lost;
    float x = 0.0f;           ///< image position of the palm / face centre, pixels, origin top-left
    float y = 0.0f;
    float radius = 0.0f;      ///< R1, pixels
    float z = 1.0f;           ///< apparent size relative to the calibrated size: 1 at calibration, > 1 nearer
    float confidence = 0.0f;  ///< 0..1
    HandShape shape = HandShape::Unknown;  ///< hands only
    float rollDeg = 0.0f;     ///< face only: in-plane rotation, degrees, + = counter-clockwise in the image
};

struct MotionFrame {
    std::int64_t frameIndex = 0;  ///< index of the source frame, from 0
    double timeS = 0.0;           ///< timestamp of the source frame, seconds (from the frame source, not a clock)
    std::array<PartEstimate, 3> parts{};  ///< indexed by PartId
    std::array<std::vector<SupportRing>, 2> chains{};  ///< support rings up each forearm, [RightHand], [LeftHand]

    PartEstimate& operator[](PartId p) { return parts[static_cast<std::size_t>(p)]; }
    const PartEstimate& operator[](PartId p) const { return parts[static_cast<std::size_t>(p)]; }
};

}  // namespace hd
