// HandAcquisition: which end of a forearm blob is the hand when the forearm is raised, and which
// blob makes a bare arm's hand.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tracker/HandAcquisition.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerSettings.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

// A face of radius 40 at (320, 150) in 640x480: its shoulders' line at y = 150 + 1.9 * 40 = 226.
FaceTrack face() {
    FaceTrack f;
    f.active = true;
    f.state = TrackState::Tracking;
    f.pos = {320, 150};
    f.r = 40;
    return f;
}

constexpr float kHandR = 20.0f;
constexpr float kMargin = 13.0f;  // two cells of a 96-cell reduction of 640 pixels
const cv::Size kFrame(640, 480);

TEST(HandAcquisition, ARaisedForearmsHandIsItsUpperEnd) {
    const TrackerTuning tuning;
    // A hand beside the face (fingertips at y 140), the elbow at chest height (y 300).
    EXPECT_TRUE(isRaisedForearm({220, 140}, {200, 300}, face(), kHandR, kFrame, kMargin, tuning));
    // Tilted by 40 degrees from the vertical: still raised.
    EXPECT_TRUE(isRaisedForearm({470, 150}, {380, 257}, face(), kHandR, kFrame, kMargin, tuning));
}

TEST(HandAcquisition, AForearmNotRaisedKeepsTheLapRule) {
    const TrackerTuning tuning;
    // The upper end at the shoulders (a hanging arm's top, or a forearm resting on the wheel).
    EXPECT_FALSE(isRaisedForearm({220, 220}, {200, 400}, face(), kHandR, kFrame, kMargin, tuning));
    // Lying across the picture (wider than tall): a shelf, or a forearm across the chest.
    EXPECT_FALSE(isRaisedForearm({100, 150}, {260, 250}, face(), kHandR, kFrame, kMargin, tuning));
    // Too short for a forearm (a hand alone): either end gives the same palm.
    EXPECT_FALSE(isRaisedForearm({220, 150}, {215, 200}, face(), kHandR, kFrame, kMargin, tuning));
    // The lower end at the face's height: a patch beside the head, not an elbow.
    EXPECT_FALSE(isRaisedForearm({420, 40}, {440, 170}, face(), kHandR, kFrame, kMargin, tuning));
}

TEST(HandAcquisition, APatchCutByTheFrameIsNoRaisedForearm) {
    const TrackerTuning tuning;
    // Skin-coloured wall running off the frame's top, its side, or its bottom.
    EXPECT_FALSE(isRaisedForearm({200, 5}, {190, 300}, face(), kHandR, kFrame, kMargin, tuning));
    EXPECT_FALSE(isRaisedForearm({3, 120}, {40, 300}, face(), kHandR, kFrame, kMargin, tuning));
    EXPECT_FALSE(isRaisedForearm({150, 100}, {120, 478}, face(), kHandR, kFrame, kMargin, tuning));
}

// A hand resting against a skin-coloured patch of the room (a door, a wall) is one blob with it.
// The blob is far larger than any arm, so its hand is where it comes nearest the lap (face + 5 face
// radii: (320, 350)), not an end of its axis (the patch's top or bottom, in the room).
TEST(HandAcquisition, AHandTouchingARoomSizedBlobIsWhereTheBlobMeetsTheBody) {
    const TrackerTuning tuning;
    cv::Mat img(kFrame, CV_8UC3, cv::Scalar(90, 110, 60));
    const cv::Scalar skin(120, 150, 205);  // BGR, inside the skin prior
    cv::rectangle(img, cv::Rect(450, 150, 190, 330), skin, cv::FILLED);
    const cv::Point2f hand(440, 350);
    cv::circle(img, cv::Point(hand), static_cast<int>(kHandR), skin, cv::FILLED);
    const SkinModel model;
    const StaticBackground statics(tuning);
    const std::vector<HandCandidate> cands =
        findHandCandidates(img, face(), HandPair{}, model, skinLevel(TrackerSettings{}.skinThreshold), false, kHandR,
                           {}, statics, tuning);
    ASSERT_FALSE(cands.empty());
    bool atTheHand = false;
    for (const HandCandidate& c : cands) atTheHand = atTheHand || std::hypot(c.palm.x - hand.x, c.palm.y - hand.y) < kHandR;
    EXPECT_TRUE(atTheHand) << "first candidate at " << cands.front().palm.x << ", " << cands.front().palm.y;
}

// Tuning set skin-none-s4, hands_on_arms at 320x240, with the face centred on the face: the bare
// right arm ran into a skin-coloured patch of the room, and that blob's far end (a corner of the
// frame, 103 px from the elbow) fitted an arm's reach and beat the forearm with its hand (18 px).
TEST(HandAcquisition, AnArmSizedBlobMakesABetterHandThanTheRoom) {
    const float maxArmPx = 135.0f;
    HandCandidate forearm;
    forearm.armLengthPx = 18.0f;
    HandCandidate room = forearm;
    room.armLengthPx = 103.0f;
    room.roomSized = true;
    EXPECT_TRUE(betterArmCandidate(forearm, room, maxArmPx));
    EXPECT_FALSE(betterArmCandidate(room, forearm, maxArmPx));
    // Of two arm-sized blobs, one within reach, and of two within reach, the longer.
    HandCandidate longer = forearm;
    longer.armLengthPx = 60.0f;
    HandCandidate tooLong = forearm;
    tooLong.armLengthPx = 200.0f;
    EXPECT_TRUE(betterArmCandidate(longer, forearm, maxArmPx));
    EXPECT_TRUE(betterArmCandidate(forearm, tooLong, maxArmPx));
    EXPECT_FALSE(betterArmCandidate(forearm, forearm, maxArmPx));
}

}  // namespace
}  // namespace hd
