#pragma once
// HandTracker: the hands' room. Acquisition (blobs on a reduced frame, HandAcquisition), then per
// frame each hand's Eq. 1-3 measurement against the other parts, its states through overlaps and
// occlusions, its own motion over the other forearm (HandMotion), the arm-end rule and the check
// against the arm's far end, its shape from the shape masks, and its forearm chain (ChainModel).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "tracker/BodyAnchors.h"
#include "tracker/FaceTracker.h"
#include "tracker/HandShapeClassifier.h"
#include "tracker/HandTrack.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerSettings.h"
#include "tracker/TrackerTuning.h"

namespace hd {

class HandTracker {
public:
    /// `settings` and `tuning` must outlive the tracker (Tracker's own copies).
    HandTracker(const TrackerSettings& settings, const TrackerTuning& tuning);
    HandTracker(const HandTracker&) = delete;
    HandTracker& operator=(const HandTracker&) = delete;

    /// [0] = the person's right hand, [1] = the left.
    const HandPair& hands() const { return hands_; }
    HandPair& hands() { return hands_; }

    /// Forgets both hands (the shape templates go back to the built-in ones).
    void reset();
    /// Marks both hands inactive (the face is gone: nothing to search them from).
    void deactivateAll();

    /// Looks for the hands not tracked (none without a face), starts them on skin blobs (by image
    /// side when both are lost; static skin of `statics` left out) and settles them within this frame.
    void acquire(const cv::Mat& img, const FaceTracker& face, const SkinModel& skin, const StaticBackground& statics,
                 std::int64_t framesSeen, int step, std::vector<ShapeEvent>& events);
    /// One frame of hand `h` (0 right, 1 left), `step` nominal frames (FrameClock) after the last;
    /// `acquiring`: settling a new track. Shape flips go to `events`, stamped `framesSeen`.
    void track(const cv::Mat& img, int h, bool acquiring, const FaceTracker& face, const SkinModel& skin,
               std::int64_t framesSeen, int step, std::vector<ShapeEvent>& events);
    /// After both hands were tracked: a hand tracked clear of the other hand and the face is
    /// checked against the far end of its arm and moved there when it lies well back along the
    /// arm: on a bare upper arm first the end of the straight forearm from its elbow
    /// (straightForearmHand), then the blob's far end (palmAtArmEnd, from the same elbow).
    void checkArmEnds(const cv::Mat& img, const FaceTracker& face, const SkinModel& skin,
                      const StaticBackground& statics);
    /// After both hands were tracked, before checkArmEnds: when both estimates have lain on one
    /// another for tuning.staleOverlapFrames, a hand whose own arm ends elsewhere (palmAtArmEnd
    /// followed from its elbow) starts again at that end.
    void separateStaleOverlap(const cv::Mat& img, const FaceTracker& face, const SkinModel& skin,
                              const StaticBackground& statics);
    /// One frame of hand `h`'s forearm chain, after both hands were tracked; keeps its motion
    /// patch for the next frame first.
    void trackChain(const cv::Mat& img, int h, const FaceTracker& face, const SkinModel& skin);

private:
    void start(int h, cv::Point2f palm, cv::Point2f forearmTowards, float r);
    /// Finds both upper arms (BodyAnchors) for this frame; none are bare without a face, and a
    /// bare arm hidden this frame (UpperArm::seen false) stays bare.
    void findUpperArms(const cv::Mat& img, const FaceTrack& face, const SkinModel& skin);
    /// From hand `h` towards its forearm (pixels, not unit): the chain's first ring where the chain
    /// saw the forearm at its last fit (chainMass above minForearmMassR2), else the upper arm's
    /// elbow (with a face, farther than R1 from the hand and within forearmSideElbowMaxFaceR face
    /// radii of it).
    cv::Point2f towardsForearm(int h, const FaceTrack& face) const;
    /// The palm at the far end of hand `h`'s arm (palmAtArmEnd from its upper arm's elbow, on the
    /// skin nothing else explains within a forearm's reach of that elbow): the arm's blob under
    /// `under`, with hand `keepHand`'s disk and forearm not counted as explained (-1: none); none
    /// when that end lies farther than forearmSideElbowMaxFaceR face radii from the elbow.
    std::optional<cv::Point2f> palmOfArm(const cv::Mat& img, const FaceTrack& face, const SkinModel& skin,
                                         const StaticBackground& statics, int h, int keepHand, cv::Point2f under) const;
    /// Distance along `u` (unit) from the hand to the palm at the end of the skin run that way,
    /// or none when the run gives no clear end; `edgeEnds`: only a run whose skin goes on to the
    /// frame's bottom edge ends (there). `endedAtUpperArm` (optional): set when the run stopped at a
    /// bare upper arm, whatever its length.
    std::optional<float> armRunEnd(const cv::Mat& img, const HandTrack& t, const HandTrack& o, const FaceTrack& face,
                                   const SkinModel& skin, cv::Point2f u, bool edgeEnds,
                                   bool* endedAtUpperArm = nullptr) const;
    void followArmToItsEnd(const cv::Mat& img, int h, HandTrack& t, const HandTrack& o, const FaceTrack& face,
                           const SkinModel& skin) const;
    /// The estimate sits where an elbow can be and the skin runs on down through its chain to
    /// where no elbow can be (tuning.elbowReachUpperArms): the hand is at the run's end. Moves it
    /// there and starts its chain again towards the old estimate, the elbow; false (nothing
    /// changed) otherwise. `u`: the unit direction from the chain's first ring to the hand;
    /// `shoulder`: the hand's shoulderOf() (used only with a face).
    bool moveFromElbowToHand(const cv::Mat& img, HandTrack& t, const HandTrack& o, const FaceTrack& face,
                             const SkinModel& skin, cv::Point2f u, cv::Point2f shoulder) const;

    const TrackerSettings& settings_;
    const TrackerTuning& tuning_;
    HandPair hands_;
    std::array<UpperArm, 2> upperArms_{};  ///< this frame's upper arms, [0] = the right (see findUpperArms)
    SearchWindow handWindow_;     ///< reused buffers
    SearchWindow forearmWindow_;  ///< reused buffers
};

}  // namespace hd
