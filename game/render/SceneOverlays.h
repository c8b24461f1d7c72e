#pragma once
// SceneOverlays: the optional extras GameScene::render draws over the driving scene, for checking what
// the tracker sees. Each null pointer = that extra is not drawn. Plain, borrowed data.

#include "render/AvatarPose.h"
#include "render/ImageView.h"
#include "sim/CarState.h"

namespace hd {

struct SceneOverlays {
    const ImageView* pip = nullptr;      ///< camera picture with the gesture overlay, top-right corner
    const AvatarPose* avatar = nullptr;  ///< the virtual person beside the road (cockpit: ahead, right)
    /// The other car of a shared world (game/sim/PeerCar.h), drawn in the peer paint (kPeerPaint);
    /// only position and orientation are used (its wheels sit at the model's rest places).
    const CarState* peerCar = nullptr;
};

}  // namespace hd
