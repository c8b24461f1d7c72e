// End-to-end: HandDrive's tracker on the synthetic driver videos (synth/), scored by the
// shared scorer against exact ground truth. Generated in memory at test time; deterministic
// (fixed seed), so the thresholds below are regression guards on measured behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "synth/SyntheticDriver.h"
#include "tests/tracker/TrackAndScore.h"
#include "tools/synth/AccuracyScore.h"
#include "tracker/FaceDetector.h"
#include "tracker/Tracker.h"
#include "tracker/TrackerTuning.h"

namespace hd {
namespace {

// Frames of the 30 fps clip the tracker sees: all, every other one (a 15 fps camera), or all but
// one in four (dropped frames). Indices and timestamps are kept; skipped frames are not scored.
enum class Frames { All, EveryOther, DropOneInFour };

bool seen(Frames frames, std::int64_t index) {
    switch (frames) {
    case Frames::All: return true;
    case Frames::EveryOther: return index % 2 == 0;
    case Frames::DropOneInFour: return index % 4 != 3;
    }
    return true;
}

// One scenario's clip as the accuracy benchmark makes it by default (noise 2).
synth::SynthConfig clip(const std::string& scenario, int width, int height, std::uint64_t seed = 1,
                        synth::Background background = synth::Background::Plain) {
    synth::SynthConfig cfg;
    cfg.seed = seed;
    cfg.background = background;
    cfg.scenario = scenario;
    cfg.width = width;
    cfg.height = height;
    cfg.noiseSigma = 2.0;  // as the accuracy benchmark's default
    return cfg;
}

synth::AccuracyReport runScenario(const std::string& scenario, int width, int height, std::uint64_t seed = 1,
                                  synth::Background background = synth::Background::Plain,
                                  Frames frames = Frames::All) {
    const synth::SynthConfig cfg = clip(scenario, width, height, seed, background);
    return trackAndScore(cfg, TrackerSettings{}, scenario, [frames](std::int64_t i) { return seen(frames, i); });
}

// Frames of the clip, from frame `from` on, in which every part of `parts` is tracked within
// `radii` times its true radius of its true position.
int framesWithPartsNearTruth(const synth::SynthConfig& cfg, std::int64_t from, std::initializer_list<PartId> parts,
                             float radii) {
    synth::SyntheticDriver driver(cfg);
    EXPECT_TRUE(driver.ok()) << driver.error();
    Tracker tracker;
    cv::Mat frame;
    MotionFrame t;
    int count = 0;
    while (driver.next(frame, t)) {
        const MotionFrame m = tracker.track(frame, t.frameIndex, t.timeS);
        if (t.frameIndex < from) continue;
        bool all = true;
        for (PartId id : parts)
            all = all && m[id].state == TrackState::Tracking &&
                  std::hypot(m[id].x - t[id].x, m[id].y - t[id].y) < radii * t[id].radius;
        count += all;
    }
    return count;
}

TEST(TrackerSynthetic, SteeringMedianErrorBelowTwoPercent) {
    const auto r = runScenario("steering", 320, 240);
    EXPECT_LT(r.medianErrorPct, 2.0);
    EXPECT_EQ(r.identitySwaps, 0);
    // Fist through the turn: measured 0.920 (0.80 before the finger reach, 0.88 with it).
    EXPECT_GT(r.shapeAccuracy, 0.90);
    EXPECT_EQ(r.handFramesLost, 0);
    EXPECT_LT(r.rollMedianErrorDeg, 5.0);
}

// Seed 2 puts the driver in front of a pale green wall whose chroma the generic skin prior
// accepts: before the background ratio and the face-size bounds the "face" swallowed the wall
// (radius 309 px at 640x480) and both hands were lost in every frame. Measured now: 0.49 %.
TEST(TrackerSynthetic, PaleWallIsNotSkin) {
    const auto r = runScenario("steering", 640, 480, 2);
    EXPECT_LT(r.medianErrorPct, 2.0);
    EXPECT_EQ(r.handFramesLost, 0);
    EXPECT_LT(r.faceMedianErrorPx, 10.0);
}

TEST(TrackerSynthetic, HeadRollMedianErrorBelowFiveDegrees) {
    const auto r = runScenario("head_roll", 320, 240);
    EXPECT_LT(r.rollMedianErrorDeg, 5.0);
    EXPECT_LT(r.medianErrorPct, 2.0);
}

TEST(TrackerSynthetic, PedalsAndDepth) {
    for (const char* s : {"pedals", "depth"}) {
        const auto r = runScenario(s, 320, 240);
        EXPECT_LT(r.medianErrorPct, 2.0) << s;
        EXPECT_EQ(r.identitySwaps, 0) << s;
    }
}

TEST(TrackerSynthetic, ShapesAreRecognisedMostOfTheTime) {
    const auto r = runScenario("shapes", 320, 240);
    EXPECT_TRUE(r.trackerGivesShapes);
    // Measured 0.943 at 320x240: 0.80 before the finger reach, 0.85 with it, and 0.93 since a
    // hand held still gets a shape mask (before, a part that converged early had none, so a
    // resting hand kept whatever shape it had while moving). Below the 95% goal; a regression
    // guard.
    EXPECT_GT(r.shapeAccuracy, 0.92);
}

// Fists on the wheel (the tuning set plain-s2, `drive` 640x480, first 600 frames): a fist's
// corners reach as far as short fingers, so by its reach alone it read open; counted, its finger
// cells (almost none) keep it a fist. Below the 95 % goal; a regression guard on measured
// behaviour: 0.739 without the finger cells, 0.900 with them.
TEST(TrackerSynthetic, SquareFistsOnTheWheelReadFist) {
    synth::SynthConfig cfg = clip("drive", 640, 480, 2);
    cfg.frames = 600;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "plain-s2 drive");
    EXPECT_GT(r.shapeAccuracy, 0.85);
}

// Fists whose chain's first ring lies on the wrong side of the forearm (seen in plain-s2 `drive`:
// the wrist leaves the fist to the upper left, the ring sits below left), so the wrist was measured
// as fingers. The forearm the mask shows now says which side is away from it. The tuning set
// plain-s4, `drive` 320x240; below the 95 % goal, a regression guard on measured behaviour: 0.882
// with the chain's side, 0.926 with the mask's.
TEST(TrackerSynthetic, TheWristSeenBesideAFistIsNoFinger) {
    const auto r = runScenario("drive", 320, 240, 4);
    EXPECT_GT(r.shapeAccuracy, 0.90);
}

// Fists on the wheel whose forearm points at the camera: the chain sees no forearm and keeps the
// direction it was started with, below the fist, while the wrist leaves it to the upper left, so the
// wrist counted as fingers. The upper arm's elbow now gives the forearm's side, and finger cells
// count only on the other side. The tuning set plain-s2, `drive` 320x240; below the 95 % goal, a
// regression guard on measured behaviour: 0.836 with the chain's side, 0.871 with the elbow's.
TEST(TrackerSynthetic, TheElbowSaysWhichSideTheWristIsOn) {
    const auto r = runScenario("drive", 320, 240, 2);
    EXPECT_GT(r.shapeAccuracy, 0.85);
}

// A hand raised to the face on an arm reaching towards the camera (the tuning set reach-s2,
// `hands_over_face` 640x480): the upper arm's hanging elbow lies 4.5 face radii below the hand, out
// of a forearm's reach, so it is not taken as the forearm's side. A regression guard on measured
// behaviour: shape 0.746 with the elbow taken at any distance, 0.894 within 2.5 face radii.
TEST(TrackerSynthetic, AHandRaisedToTheFaceIsOutOfReachOfAHangingElbow) {
    synth::SynthConfig cfg = clip("hands_over_face", 640, 480, 2);
    cfg.armReach = 1.0;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "reach-s2 hands_over_face");
    EXPECT_GT(r.shapeAccuracy, 0.85);
}

// Arms reaching towards the camera (the tuning set reach-s2, `cross_hands`): a hand held back on its
// own forearm stays there while the hand goes on, unless it is checked against its arm's far end
// (HandTracker::checkArmEnds). Measured: 4.26 % and 4 swaps at 320x240, 16.10 % and 2 at 640x480
// before the check; 1.33 % and 0, 6.89 % and 1 with it. At 640x480 the hand left behind was then
// passed over by the other hand, and both estimates followed that one hand for the rest of the
// clip; parted again (HandTracker::separateStaleOverlap), 1.12 % and 1.
TEST(TrackerSynthetic, AHandReachingForwardIsAtItsArmsEnd) {
    synth::SynthConfig cfg = clip("cross_hands", 320, 240, 2);
    cfg.armReach = 1.0;
    const auto small = trackAndScore(cfg, TrackerSettings{}, "reach-s2 cross_hands 320x240");
    EXPECT_LT(small.medianErrorPct, 2.0);
    EXPECT_EQ(small.identitySwaps, 0);
    cfg.width = 640;
    cfg.height = 480;
    const auto large = trackAndScore(cfg, TrackerSettings{}, "reach-s2 cross_hands 640x480");
    EXPECT_LT(large.medianErrorPct, 2.0);
}

// Two estimates that merged on one hand stay merged, and the other hand goes unseen, unless each
// arm is followed from its elbow to where it ends (HandTracker::separateStaleOverlap). The tuning
// set reach-short-s3 (bare forearms reaching forward), `hands_on_arms` 640x480: 5.29 % and 247
// frames swapped before; 1.72 % and 100 with it (the swap events 1 -> 3: put right, it swaps again).
TEST(TrackerSynthetic, MergedEstimatesPartWhereAnArmEndsElsewhere) {
    synth::SynthConfig cfg = clip("hands_on_arms", 640, 480, 3);
    cfg.armReach = 1.0;
    cfg.sleeve = synth::Sleeve::Short;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "reach-short-s3 hands_on_arms 640x480");
    EXPECT_LT(r.medianErrorPct, 2.5);
    EXPECT_LT(r.swapFrames, 150);
}

// A cluttered room (shapes in skin-like colours behind the person): before the background
// ratio the right hand was acquired on a beige rectangle (worst median 18 % of the diagonal).
// Measured now at 320x240: 0.69 % (steering), 1.55 % (cross_hands, worst of all scenarios).
TEST(TrackerSynthetic, ClutteredBackgroundIsNotSkin) {
    for (const char* s : {"steering", "cross_hands"}) {
        const auto r = runScenario(s, 320, 240, 1, synth::Background::Cluttered);
        EXPECT_LT(r.medianErrorPct, 2.0) << s;
        EXPECT_EQ(r.handFramesLost, 0) << s;
    }
}

// Fig. 7 of the paper: (1-a) crossed hands, (1-b) crossed arms, (2-a) hands piled on arms,
// (2-b) hands covering the face. The goal is no identity swap at all; measured at 320x240 the
// scorer still counts 2 swap events in 1-b and none in the others (see TRACKER.md), so these
// guards hold the median accuracy, the absence of lost frames and the measured swap counts.
TEST(TrackerSynthetic, Fig7CrossedHandsAndArms) {
    for (const char* s : {"cross_hands", "cross_arms"}) {
        const auto r = runScenario(s, 320, 240);
        EXPECT_LT(r.medianErrorPct, 2.0) << s;
        // cross_arms had 2 swap events until a hand over the other forearm was carried by its own
        // motion and put back at the end of its arm (95th percentile error then 18 %, now 1.7 %).
        EXPECT_EQ(r.identitySwaps, 0) << s;
        EXPECT_LT(r.p95ErrorPct, 4.0) << s;
        EXPECT_EQ(r.handFramesLost, 0) << s;
    }
}

TEST(TrackerSynthetic, Fig7HandsOnArmsAndOverFace) {
    const auto a = runScenario("hands_on_arms", 320, 240);
    EXPECT_LT(a.medianErrorPct, 2.0);
    EXPECT_EQ(a.identitySwaps, 0);
    const auto f = runScenario("hands_over_face", 320, 240);
    EXPECT_LT(f.medianErrorPct, 2.0);
    EXPECT_EQ(f.identitySwaps, 0);
    EXPECT_GT(f.occlusions, 0);
    for (double t : f.recoveryS) EXPECT_LT(t, 1.0);  // every occlusion by the hand recovered within 1 s
}

// A 15 fps camera (every other frame of the 30 fps clips, timestamps kept): the tracker's
// dynamics count nominal frames from the timestamps (FrameClock), so its prediction, occlusion
// and overlap times stay what they are at 30 fps. Measured at 320x240 (median % / lost
// hand-frames): steering 1.07 / 0, cross_hands 2.27 / 0, cross_arms 0.75 / 0, hands_on_arms
// 1.37 / 0, hands_over_face 1.04 / 0, drive 0.85 / 0; hands_on_arms and hands_over_face have one
// swap (as with frame counts), so swaps are not guarded here. cross_hands was 1.65 % and 0 swaps
// until a hand just out of a crossing could pass under the other forearm (TRACKER.md addition
// 24): at 15 fps the left hand comes out of the crossing 2 R1 behind, its flow is half the
// hand's, and the skin it is then left to is the forearms' crossing (1 swap now). Held at 2.4 %.
TEST(TrackerSynthetic, FifteenFramesPerSecondStillTracked) {
    for (const char* s : {"steering", "cross_hands", "cross_arms", "hands_on_arms", "hands_over_face", "drive"}) {
        const auto r = runScenario(s, 320, 240, 1, synth::Background::Plain, Frames::EveryOther);
        EXPECT_GT(r.handSamples, 0) << s;
        EXPECT_LT(r.medianErrorPct, std::string(s) == "cross_hands" ? 2.4 : 2.0) << s;
        EXPECT_EQ(r.handFramesLost, 0) << s;
    }
    // Crossed forearms: the hand over the other arm is still carried to the right side.
    const auto a = runScenario("cross_arms", 320, 240, 1, synth::Background::Plain, Frames::EveryOther);
    EXPECT_EQ(a.identitySwaps, 0);
    EXPECT_LT(a.p95ErrorPct, 4.0);
}

// One frame in four dropped (timestamps kept): the frame after a gap is predicted two nominal
// frames ahead. Measured at 320x240: steering 1.09 %, drive 0.80 %, cross_arms 0.71 %, no hand
// lost. (cross_hands, the two hands passing through each other, is on a knife edge there: one
// swap, median 2.02 %; with frame counts instead of timestamps it had none, see TRACKER.md.)
TEST(TrackerSynthetic, DroppedFramesStillTracked) {
    for (const char* s : {"steering", "drive", "cross_arms"}) {
        const auto r = runScenario(s, 320, 240, 1, synth::Background::Plain, Frames::DropOneInFour);
        EXPECT_LT(r.medianErrorPct, 2.0) << s;
        EXPECT_EQ(r.handFramesLost, 0) << s;
        EXPECT_EQ(r.identitySwaps, 0) << s;
    }
}

// A far person (face 12 % of the frame height, tuning set far-s2): at 640x480 the resting fist
// is a dozen cells of the 96-cell search frame and was never found; the search frame is made
// finer until a hand's R1 spans acquireMinCellsPerR1 cells.
TEST(TrackerSynthetic, FarPersonBothHandsFoundAtOnce) {
    synth::SynthConfig cfg = clip("pedals", 640, 480, 2);
    cfg.faceHeightShare = 0.12;
    cfg.frames = 30;
    EXPECT_EQ(framesWithPartsNearTruth(cfg, 3, {PartId::RightHand, PartId::LeftHand}, 2.0f), 27);
}

// A skin-coloured room (tuning set skin-s2, 640x480, steering): the cascade finds this face, and
// its radius (so the guessed R1) is larger than the skin fallback's for the same face; the right
// fist's blob was 0.76 disks of that R1, under the smallest hand blob (0.8 disks then), and the
// right hand was acquired on a wall patch instead (38 % of the diagonal off for the whole clip).
TEST(TrackerSynthetic, FistBesideASkinColouredRoomIsAcquired) {
    synth::SynthConfig cfg = clip("steering", 640, 480, 2, synth::Background::Skin);
    cfg.frames = 30;
    EXPECT_EQ(framesWithPartsNearTruth(cfg, 0, {PartId::RightHand}, 1.0f), 30);
}

TEST(TrackerSynthetic, ShapeTemplatesCanBeRecalibratedFromATrackedHand) {
    // calibrateShape takes the hand's last shape histogram as the new template; it needs a hand
    // measured with a shape vote, and refuses the face and Unknown.
    synth::SynthConfig cfg;
    cfg.scenario = "shapes";
    cfg.width = 320;
    cfg.height = 240;
    synth::SyntheticDriver driver(cfg);
    ASSERT_TRUE(driver.ok()) << driver.error();
    Tracker tracker;
    cv::Mat frame;
    MotionFrame truth;
    bool calibrated = false;
    for (std::int64_t i = 0; i < 60 && driver.next(frame, truth); ++i) {
        const MotionFrame m = tracker.track(frame, i, static_cast<double>(i) / cfg.fps);
        if (i > 20 && m[PartId::RightHand].state == TrackState::Tracking && truth[PartId::RightHand].shape == HandShape::Open)
            calibrated = calibrated || tracker.calibrateShape(PartId::RightHand, HandShape::Open);
    }
    EXPECT_TRUE(calibrated);
    EXPECT_FALSE(tracker.calibrateShape(PartId::Face, HandShape::Open));
    EXPECT_FALSE(tracker.calibrateShape(PartId::LeftHand, HandShape::Unknown));
}

// The first 200 frames of the tuning set sleeve-none-s3's drive (bare arms).
synth::SynthConfig bareArmsDrive(int width, int height) {
    synth::SynthConfig cfg = clip("drive", width, height, 3);
    cfg.sleeve = synth::Sleeve::None;
    cfg.frames = 200;
    return cfg;
}

// Bare arms (tuning set sleeve-none-s3, drive, first 200 frames): the left hand rests with its
// forearm pointing at the camera, so its chain starts downwards; when the hand drops to the
// bottom edge (reverse), the chain slips past it and the estimate used to climb the bare arm to
// the shoulder and stay there (median 28 % over the whole drive). The arm-end rule now refuses
// a move towards the shoulder and follows the arm back down to the hand at the edge.
TEST(TrackerSynthetic, BareArmLoweredToTheEdgeKeepsItsHand) {
    const auto r = trackAndScore(bareArmsDrive(320, 240), TrackerSettings{}, "sleeve-none-s3 drive");
    EXPECT_LT(r.medianErrorPct, 2.0);
    EXPECT_LT(r.p95ErrorPct, 5.0);
    EXPECT_EQ(r.handFramesLost, 0);
}

// The tuning set sleeve-short-s2, `drive` 320x240: the left hand drops from the raised pedal zone
// past its elbow (frames 505-525) towards its own chain, which hung below it; the rings took the
// hand's skin and the estimate stayed on the elbow, 30-50 px above the hand, until frame 760. The
// estimate is now moved down the arm to the hand and the chain started again towards the elbow.
// Frames 530-759 with the left hand within 1.5 radii of the truth: 0 of 230 before, 230 after.
TEST(TrackerSynthetic, AHandLoweredPastItsElbowLeavesTheElbow) {
    synth::SynthConfig cfg = clip("drive", 320, 240, 2);
    cfg.sleeve = synth::Sleeve::Short;
    cfg.frames = 760;
    EXPECT_GT(framesWithPartsNearTruth(cfg, 530, {PartId::LeftHand}, 1.5f), 200);
}

// The tuning set sleeve-short-s2, `hands_on_arms` 640x480: each hand moves inward along its own
// bare forearm, and both estimates stayed at the elbow ends, 120 px behind (median 8.66 %). The
// palms at the arms' ends were found, but the hand's-width test there took R1, grown with the
// forearm's skin (32 px against the drawn hand's 20), and failed; it is now held to a share of the
// face's radius (1.06 %).
TEST(TrackerSynthetic, AHandMovedAlongItsBareForearmIsAtItsPalm) {
    synth::SynthConfig cfg = clip("hands_on_arms", 640, 480, 2);
    cfg.sleeve = synth::Sleeve::Short;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "sleeve-short-s2 hands_on_arms 640x480");
    EXPECT_LT(r.medianErrorPct, 2.0);
    EXPECT_EQ(r.handFramesLost, 0);
}

// The tuning set exposure-s2: the left hand comes out of the crossing under the right forearm.
// Carried by the flow of that forearm's edges, its estimate stayed at the crossing (median 4.08 %,
// the hands swapped when they crossed back).
TEST(TrackerSynthetic, HandPassingUnderTheOtherForearmIsFollowed) {
    synth::SynthConfig cfg = clip("cross_hands", 640, 480, 2);
    cfg.exposureChanges = true;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "exposure-s2 cross_hands");
    EXPECT_LT(r.medianErrorPct, 2.0);
    EXPECT_EQ(r.identitySwaps, 0);
}

// The tuning set sleeve-none-s3, drive at 640x480: the right hand rests in front of the bare left
// upper arm while the left hand goes down. Hidden behind the hands, that arm read "not bare", the
// arm-end rule ran on up it, and the right hand's estimate stayed on the left shoulder from frame
// 48 on (p95 24.78 %, 1 swap in these 200 frames). A hidden bare arm now stays bare (5.84 %, 0).
TEST(TrackerSynthetic, HandRestingOnAHiddenBareUpperArmStaysThere) {
    const auto r = trackAndScore(bareArmsDrive(640, 480), TrackerSettings{}, "sleeve-none-s3 drive 640x480");
    EXPECT_LT(r.p95ErrorPct, 8.0);
    EXPECT_EQ(r.identitySwaps, 0);
}

// A skin-coloured room and bare arms (tuning set skin-none-s4, hands_on_arms, 320x240): a hand
// touching the room's skin-coloured things is one blob with them, far larger than an arm, and the
// hand was put at the end of that blob's axis, in the room (median 22.76 %). Such a blob's hand is
// now the cell nearest the lap (measured 5.56 %).
TEST(TrackerSynthetic, HandTouchingASkinColouredRoomIsFoundWhereItMeetsTheBody) {
    synth::SynthConfig cfg = clip("hands_on_arms", 320, 240, 4, synth::Background::Skin);
    cfg.sleeve = synth::Sleeve::None;
    const auto r = trackAndScore(cfg, TrackerSettings{}, "skin-none-s4 hands_on_arms");
    EXPECT_LT(r.medianErrorPct, 8.0);
}

// A head rolled 25 degrees (plain-s1 `head_roll`, 640x480, frame 60) is no frontal face upright;
// the look turned by +20 degrees (the way it rolled) finds it, centred on it, and the look turned
// the other way does not.
TEST(FaceDetectorTurned, ARolledHeadIsFoundTurnedTheWayItRolled) {
    if (findFaceCascade().empty()) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
    synth::SynthConfig cfg = clip("head_roll", 640, 480);
    synth::SyntheticDriver driver(cfg);
    ASSERT_TRUE(driver.ok()) << driver.error();
    cv::Mat frame;
    MotionFrame truth;
    ASSERT_TRUE(driver.render(60, frame, truth));
    const PartEstimate& face = truth[PartId::Face];
    ASSERT_GT(face.rollDeg, 20.0f);
    FaceDetector detector("", 160);
    const float side = TrackerTuning{}.faceReverifySideFaceR * face.radius;
    const cv::Rect around(static_cast<int>(face.x - 0.5f * side), static_cast<int>(face.y - 0.5f * side),
                          static_cast<int>(side), static_cast<int>(side));
    const FaceVerifyParams p;
    EXPECT_FALSE(detector.verify(frame, around, p).has_value());
    EXPECT_FALSE(detector.verify(frame, around, p, -20.0).has_value());
    const auto turned = detector.verify(frame, around, p, 20.0);
    ASSERT_TRUE(turned.has_value());
    const float cx = static_cast<float>(turned->x) + 0.5f * static_cast<float>(turned->width);
    const float cy = static_cast<float>(turned->y) + 0.5f * static_cast<float>(turned->height);
    EXPECT_LT(std::hypot(cx - face.x, cy - face.y), 0.2f * face.radius);  // measured 3.6 px of 45
}

// A skin-coloured room and bare arms (tuning set skin-none-s4, 320x240): the face is kept from the
// patch beside it on the cascade's leash. The roll followed the rolling head only once the eye line
// was looked for about the cascade's centre and the cascade looked turned too (14.2 degrees off
// before, 2.8 after); a hand over the face no longer sets an axis roll 41 degrees off (24.5 -> 1.5).
TEST(TrackerSynthetic, RollInASkinColouredRoomFollowsTheHeadAndIgnoresAHand) {
    for (const char* scenario : {"head_roll", "hands_over_face"}) {
        synth::SynthConfig cfg = clip(scenario, 320, 240, 4, synth::Background::Skin);
        cfg.sleeve = synth::Sleeve::None;
        const auto r = trackAndScore(cfg, TrackerSettings{}, std::string("skin-none-s4 ") + scenario);
        EXPECT_LT(r.rollMedianErrorDeg, 5.0) << scenario;
    }
}

}  // namespace
}  // namespace hd
