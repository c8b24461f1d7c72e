#pragma once
// TrackingViews: the two checks of what the tracker sees, built from one tracked frame for the
// renderer: the camera picture with the gesture overlay drawn on it (the picture-in-picture), and
// the pose of the virtual person. Used by the window game and by headless recorded drives, so a
// video shows exactly what the window shows.

#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "gesture/GestureView.h"
#include "render/AvatarPose.h"
#include "render/ImageView.h"
#include "render/SceneOverlays.h"
#include "tracker/MotionFrame.h"

namespace hd {

/// The virtual person's pose: every position about the gestures' body reference (the smoothed face
/// centre), in face radii, as the camera saw it.
AvatarPose avatarPoseOf(const MotionFrame& motion, const GestureView& view, bool mirrored);

class TrackingViews {
public:
    /// A new tracked frame (8-bit BGR). The picture is redrawn only when the frame index changes.
    void update(const cv::Mat& image, const MotionFrame& motion, const GestureView& view, bool mirrored);
    /// The overlays to hand to GameScene::render (null when both are off or nothing was seen yet).
    /// Valid until the next update().
    const SceneOverlays* overlays(bool pictureInPicture, bool virtualPerson);

private:
    cv::Mat canvas_;
    std::int64_t frame_ = -1;
    ImageView picture_;
    AvatarPose pose_;
    SceneOverlays overlays_;
};

}  // namespace hd
