#include "app/TrackingViews.h"

#include "app/GestureOverlay.h"

namespace hd {

AvatarPose avatarPoseOf(const MotionFrame& motion, const GestureView& view, bool mirrored) {
    const float r = view.faceRadiusPx > 0.0f ? view.faceRadiusPx : 1.0f;
    auto hand = [&](PartId id) {
        const PartEstimate& e = motion[id];
        return AvatarHand{(e.x - view.faceX) / r, (e.y - view.faceY) / r, e.state != TrackState::Lost, e.shape == HandShape::Fist};
    };
    AvatarPose p;
    const PartEstimate& f = motion[PartId::Face];
    if (f.state != TrackState::Lost) {
        p.faceX = (f.x - view.faceX) / r;
        p.faceY = (f.y - view.faceY) / r;
        p.faceRollRad = f.rollDeg * 0.017453292519943295f;
    }
    p.right = hand(PartId::RightHand);
    p.left = hand(PartId::LeftHand);
    p.mirrored = mirrored;
    return p;
}

void TrackingViews::update(const cv::Mat& image, const MotionFrame& motion, const GestureView& view, bool mirrored) {
    pose_ = avatarPoseOf(motion, view, mirrored);
    if (image.empty() || image.type() != CV_8UC3 || motion.frameIndex == frame_) return;
    frame_ = motion.frameIndex;
    image.copyTo(canvas_);
    drawGestureOverlay(canvas_, motion, view);
    picture_ = ImageView{canvas_.cols, canvas_.rows, canvas_.data, PixelOrder::Bgr, frame_};
}

const SceneOverlays* TrackingViews::overlays(bool pictureInPicture, bool virtualPerson) {
    if (frame_ < 0) return nullptr;
    overlays_.pip = pictureInPicture && picture_.valid() ? &picture_ : nullptr;
    overlays_.avatar = virtualPerson ? &pose_ : nullptr;
    return overlays_.pip || overlays_.avatar ? &overlays_ : nullptr;
}

}  // namespace hd
