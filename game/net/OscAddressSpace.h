#pragma once
// OscAddressSpace: HandDrive's OSC address space, version 1 (the README's table, "OSC address
// space v1", is the user-facing copy of this file; change both together, and bump the version
// for any change an existing receiver would misread).
//
// One bundle per tracked frame, time-tagged with the frame's timestamp:
//   /handdrive/frame     iidii    seq, frame index, frame time s, image width px, image height px
//   /handdrive/part      sssfffffff  part, state, shape, x 0..1, y 0..1, x px, y px, radius px, z, confidence
//                         (one per part: right_hand, left_hand, face)
//   /handdrive/face      f        face roll, degrees, + = counter-clockwise in the image
//   /handdrive/controls  fsff     steer -1..1, zone, throttle 0..1, brake 0..1   (play/drive only)
//   /handdrive/car       dfffffi  sim time s, x, y, z m, yaw rad, speed m/s, lap (play/drive only)
// Hand-shape changes, as their own messages when they happen:
//   /handdrive/shape     ssi      hand, "press"|"release", seq of the frame it happened in
// Anyone may send a lone /handdrive/controls message (no bundle, no sequence) to drive the car.

#include <string_view>

namespace hd::osc {

inline constexpr int kAddressSpaceVersion = 1;

inline constexpr std::string_view kFrameAddress = "/handdrive/frame";
inline constexpr std::string_view kFrameTypes = "iidii";
inline constexpr std::string_view kPartAddress = "/handdrive/part";
inline constexpr std::string_view kPartTypes = "sssfffffff";
inline constexpr std::string_view kFaceAddress = "/handdrive/face";
inline constexpr std::string_view kFaceTypes = "f";
inline constexpr std::string_view kControlsAddress = "/handdrive/controls";
inline constexpr std::string_view kControlsTypes = "fsff";
inline constexpr std::string_view kCarAddress = "/handdrive/car";
inline constexpr std::string_view kCarTypes = "dfffffi";
inline constexpr std::string_view kShapeAddress = "/handdrive/shape";
inline constexpr std::string_view kShapeTypes = "ssi";

// Ranges a receiver accepts; anything outside (or NaN, inf) rejects the whole packet.
inline constexpr float kMaxImageSidePx = 16384.0f;      ///< width, height: 1 .. this
inline constexpr float kMinNormalised = -1.0f;          ///< a predicted part may sit off the picture
inline constexpr float kMaxNormalised = 2.0f;
inline constexpr float kMaxAbsPx = 65536.0f;            ///< pixel coordinates and radii
inline constexpr float kMaxZ = 100.0f;                  ///< z: 0 .. this
inline constexpr float kMaxAbsRollDeg = 360.0f;
inline constexpr float kMaxAbsWorldM = 1.0e6f;          ///< car position
inline constexpr float kMaxAbsSpeedMps = 1000.0f;
inline constexpr float kMaxAbsYawRad = 100.0f;          ///< yaw is not wrapped by every sender
inline constexpr double kMaxTimeS = 1.0e9;              ///< frame and simulation times: 0 .. this

}  // namespace hd::osc
