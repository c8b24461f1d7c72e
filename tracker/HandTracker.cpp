#include "tracker/HandTracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "tracker/BodyAnchors.h"
#include "tracker/ChainModel.h"
#include "tracker/HandAcquisition.h"
#include "tracker/HandMotion.h"
#include "tracker/PartMeasurement.h"
#include "tracker/PointMath.h"

namespace hd {

namespace {

// A hand is wider than its forearm: skin `halfWidthPx` to both sides of `palm` across the arm
// (`across`, unit) says a run or a blob ends at a hand, not at a forearm cut by a sleeve or a mask.
bool handWideAt(const cv::Mat& img, const SkinModel& skin, int level, cv::Point2f palm, cv::Point2f across,
                float halfWidthPx) {
    for (float side : {-1.0f, 1.0f}) {
        const cv::Point2f p = palm + across * (side * halfWidthPx);
        if (!skin.isSkin(img, {cvRound(p.x), cvRound(p.y)}, level)) return false;
    }
    return true;
}

// A hand on skin that never moves (StaticBackground) may be on the room's skin, not its own.
bool onStaticSkin(const HandTrack& t, const StaticBackground& statics) {
    return t.active && statics.diskOnStatic(t.pos, t.r);
}

}  // namespace

HandTracker::HandTracker(const TrackerSettings& settings, const TrackerTuning& tuning)
    : settings_(settings), tuning_(tuning) {
    reset();
}

void HandTracker::reset() {
    for (HandTrack& h : hands_) {
        h = HandTrack{};
        h.shape = HandShapeClassifier(settings_.shapeHysteresisFrames, settings_.shapeMargin);
    }
    upperArms_ = {};
}

void HandTracker::deactivateAll() {
    for (HandTrack& t : hands_) t.active = false;
}

// ---------------------------------------------------------------------------------------------
// Acquisition
// ---------------------------------------------------------------------------------------------

void HandTracker::start(int h, cv::Point2f palm, cv::Point2f forearmTowards, float r) {
    HandTrack& t = hands_[static_cast<std::size_t>(h)];
    // The shape templates (perhaps recalibrated) and the calibrated R1 survive a restart.
    HandShapeClassifier keep = t.shape;
    keep.resetState();
    const float rCal = t.rCal;
    t = HandTrack{};
    t.shape = keep;
    t.active = true;
    t.state = TrackState::Tracking;
    t.pos = palm;
    t.r = r;
    t.rCal = rCal;
    t.calFrames = rCal > 0 ? tuning_.calibrationFrames : 0;
    t.conf = tuning_.startConfidence;
    t.rings = straightChain(palm, r, forearmTowards, settings_.ringsPerArm, settings_.ringRadiusScale * r);
    t.elbow = t.rings.empty() ? forearmTowards : cv::Point2f{t.rings.back().x, t.rings.back().y};
}

void HandTracker::acquire(const cv::Mat& img, const FaceTracker& face, const SkinModel& skin,
                          const StaticBackground& statics, std::int64_t framesSeen, int step,
                          std::vector<ShapeEvent>& events) {
    if (!face.active()) return;
    const bool needR = !hands_[0].active, needL = !hands_[1].active;
    if (!needR && !needL) return;
    const float rGuess = newHandRadius(hands_, face.face(), tuning_);
    findUpperArms(img, face.face(), skin);
    std::vector<HandCandidate> cands =
        findHandCandidates(img, face.face(), hands_, skin, hd::skinLevel(settings_.skinThreshold), settings_.mirrored,
                           rGuess, upperArms_, statics, tuning_);
    std::array<bool, 2> used{false, false};
    std::vector<bool> taken(cands.size(), false);
    // A bare arm that hangs from a shoulder is that shoulder's hand (BodyAnchors); other blobs go
    // by side (right hand on the image's left when unmirrored), then anything left. Of the blobs
    // that start at one elbow, betterArmCandidate picks the hand's (seen on the real tuning set:
    // a stub of the elbow's own skin cut off the forearm; on skin-coloured rooms: the arm run into
    // the room).
    const float maxArmPx = tuning_.maxForearmFromElbowFaceR * face.face().r;
    for (int h = 0; h < 2; ++h) {
        if (hands_[static_cast<std::size_t>(h)].active) continue;
        std::size_t best = cands.size();
        for (std::size_t c = 0; c < cands.size(); ++c)
            if (!taken[c] && cands[c].hand == h &&
                (best == cands.size() || betterArmCandidate(cands[c], cands[best], maxArmPx)))
                best = c;
        if (best == cands.size()) continue;
        start(h, cands[best].palm, cands[best].towards, rGuess);
        taken[best] = true;
        used[static_cast<std::size_t>(h)] = true;
    }
    // A hand held in front of its bare upper arm was masked with the arm: its blobs as before.
    const bool stillNeeded = !hands_[0].active || !hands_[1].active;
    if (stillNeeded && (upperArms_[0].bare || upperArms_[1].bare)) {
        cands = findHandCandidates(img, face.face(), hands_, skin, hd::skinLevel(settings_.skinThreshold),
                                   settings_.mirrored, rGuess, {}, statics, tuning_);
        taken.assign(cands.size(), false);
    }
    for (int h = 0; h < 2; ++h) {
        if (hands_[static_cast<std::size_t>(h)].active) continue;
        for (std::size_t c = 0; c < cands.size(); ++c) {
            if (taken[c] || cands[c].hand >= 0) continue;
            const bool bothLost = needR && needL;
            if (bothLost && cands[c].side * imageSideSign(h, settings_.mirrored) < 0) continue;
            start(h, cands[c].palm, cands[c].towards, rGuess);
            taken[c] = true;
            used[static_cast<std::size_t>(h)] = true;
            break;
        }
    }
    for (int h = 0; h < 2; ++h)
        if (used[static_cast<std::size_t>(h)]) {
            // Settle the new hand on its blob within this frame.
            track(img, h, true, face, skin, framesSeen, step, events);
        }
}

// ---------------------------------------------------------------------------------------------
// Tracking
// ---------------------------------------------------------------------------------------------

// Sleeves do not come off while a person drives: an upper arm that was bare and is now hidden
// (the hands and forearms in front of it, the samples beside them left out) stays bare, hanging
// as it last did. Judged afresh it read "not bare" (no samples), and on the tuning set
// sleeve-none-s3 (drive, 640x480) a hand resting in front of the other upper arm was then moved
// up that arm by the arm-end rule and stayed on its shoulder for the rest of the drive. (An arm
// that reads clothed is believed at once: a memory of 2 s for those too, against a raised arm
// read beside itself, cost 13 Fig. 7 swaps on the tuning sets.)
void HandTracker::findUpperArms(const cv::Mat& img, const FaceTrack& face, const SkinModel& skin) {
    for (std::size_t h = 0; h < 2; ++h) {
        UpperArm& arm = upperArms_[h];
        if (!face.active) {
            arm = UpperArm{};
            continue;
        }
        UpperArm now = findUpperArm(img, face, static_cast<int>(h), settings_.mirrored, hands_, skin,
                                    hd::skinLevel(settings_.skinThreshold), tuning_);
        if (!now.seen && arm.bare) {
            now.elbow = now.shoulder + (arm.elbow - arm.shoulder);
            now.bare = true;
        }
        arm = now;
    }
}

void HandTracker::track(const cv::Mat& img, int h, bool acquiring, const FaceTracker& faceTracker,
                        const SkinModel& skin, std::int64_t framesSeen, int step, std::vector<ShapeEvent>& events) {
    const TrackerTuning& tune = tuning_;
    if (h == 0) findUpperArms(img, faceTracker.face(), skin);
    HandTrack& t = hands_[static_cast<std::size_t>(h)];
    if (!t.active) return;
    const HandTrack& o = hands_[static_cast<std::size_t>(1 - h)];
    const FaceTrack& face = faceTracker.face();
    const float stepF = static_cast<float>(step);  // nominal frames since the last frame
    cv::Point2f pred = t.pos + t.vel * stepF;
    const bool touchingOther = o.active && dist(pred, o.pos) < tune.handsOverlapScale * (t.r + o.r);
    // Over the other forearm (Fig. 7, 1-b) the skin under the hand is that arm's too: its rings
    // claim it as soon as the estimate lags the hand by about R1, and the skin centroid then
    // settles on one of the forearms. There the hand's own motion (handMotion) predicts it and
    // the skin measurement only nudges it (overArmSkinPull).
    //
    // Just out of an overlap with the other hand (Fig. 7, 1-a), a crossing hand may go on under the
    // other forearm instead (exposure-s2 cross_hands). The flow at its estimate then follows that
    // forearm's edges, which stand still, and the estimate stayed at the crossing while the hand
    // went on. A flow much slower than the hand was moving leaves it to its velocity and its own
    // skin (the competitors take the forearm's).
    const bool onOtherArm =
        o.active && !touchingOther && !acquiring && nearRings(t.pos, o.rings, tune.onOtherArmR1 * t.r);
    const bool justCrossed = t.sinceOverlapFrames < tune.crossingFrames;
    bool moving = false;  // predicted by handMotion
    if (onOtherArm) {
        if (const auto moved = handMotion(img, t, tune)) {
            const bool passingUnder = justCrossed && length(moved->x, moved->y) <
                                                         tune.crossingStillFlowShare * length(t.vel.x, t.vel.y) * stepF;
            if (!passingUnder) {
                pred = t.pos + *moved;
                moving = true;
            }
        }
    }
    const bool nearOther = o.active && dist(pred, o.pos) < tune.handsOverlapScale * (t.r + o.r);
    const bool nearFace = face.active && dist(pred, face.pos) < face.r + tune.nearFaceR1 * t.r;
    SearchWindow& w = handWindow_;
    sampleWindow(w, img, skin, pred, settings_.handWindowScale * t.r, settings_.gridSize,
                 hd::skinLevel(settings_.skinThreshold), nearFace || nearOther ? Edges::ContourAndLuma : Edges::Contour,
                 tune, true);
    // Two hands on top of each other (Fig. 7, 1-a): the cells cannot be split between them, and
    // letting them compete deadlocks each estimate on the other's path. Both then read the
    // merged blob and lean on their motion prediction; identities are checked when they part.
    t.overlapFrames = nearOther ? t.overlapFrames + step : 0;
    t.sinceOverlapFrames = nearOther ? 0 : std::min(t.sinceOverlapFrames + step, HandTrack::kLongAgoFrames);
    // The other hand, both forearms (this hand's own too: its forearm must not pull it), the face
    // and the neck.
    std::vector<Competitor> others;
    for (int g = 0; g < 2; ++g) {
        const HandTrack& u = hands_[static_cast<std::size_t>(g)];
        if (!u.active) continue;
        if (g != h) others.push_back({u.pos, u.r});
        appendForearm(others, u);
    }
    faceTracker.appendCompetitors(others);
    for (const UpperArm& arm : upperArms_)
        if (arm.bare) others.push_back(arm.competitor());
    Measurement m = measurePart(w, pred, t.r, tune.handMeasureR1, others, settings_.colorWeight, settings_.edgeWeight,
                                acquiring ? tune.handAcquireIterations : tune.handTrackIterations, true, tune,
                                settings_.palmWeight);
    const float diskArea = static_cast<float>(CV_PI) * t.r * t.r;
    if (!m.valid || m.area < tune.minHandAreaDisks * diskArea) {
        // No own skin: predicted (occluded) for a while, then lost and searched for again.
        t.pos = pred;
        t.vel = decayed(t.vel,
                        nearOther && t.overlapFrames < tune.overlapDecayFrames ? tune.missOverlapVelocityKeep
                                                                               : tune.missVelocityKeep,
                        step);
        t.conf = tune.handMissConfidence;
        t.state = TrackState::Occluded;
        t.shape.updateUnknown();
        t.histValid = false;
        // Hidden behind something that can hide a hand (the other hand or arm, the face):
        // occluded, predicted, for up to maxOccludedFrames. Gone with nothing in front of it
        // (out of the picture, dropped to the lap): lost after a few frames, and searched for.
        const bool occluder = nearOther || nearFace || (o.active && nearRings(pred, o.rings, t.r, tune.occluderRingR2));
        const int limit = occluder ? settings_.maxOccludedFrames : tune.unseenToLostFrames;
        t.missFrames += step;
        if (t.missFrames > limit || acquiring) {
            t.active = false;
            t.state = TrackState::Lost;
            t.rings.clear();
        }
        return;
    }
    t.missFrames = 0;
    const cv::Point2f prev = t.pos;
    const bool ambiguous = nearOther || (nearFace && m.fill > tune.ambiguousFaceFill);
    if (ambiguous && !acquiring) {
        // Two skin parts overlap: the split of the cells between them is uncertain, so the
        // motion prediction weighs as much as the measurement and the velocity is kept.
        if (nearOther) {
            // Crossing hands pass through each other within a few frames: pure prediction then.
            // A hand that stays on the other one (resting on its arm) is measured again,
            // gently, so that the estimate does not drift away on a dying velocity.
            const float pull = t.overlapFrames < tune.pureOverlapFrames ? 0.0f : tune.overlapPull;
            t.pos = pred + pull * (m.p - pred);
            if (t.overlapFrames >= tune.overlapDecayFrames) t.vel = decayed(t.vel, tune.overlapVelocityKeep, step);
            t.state = TrackState::Occluded;
            t.conf = tune.handOverlapConfidence;
        } else {
            t.pos = tune.overFacePredictionWeight * pred + tune.overFaceMeasureWeight * m.p;
            t.state = TrackState::Tracking;
            t.conf = tune.handOverFaceConfidence;
        }
    } else {
        t.pos = moving ? pred + tune.overArmSkinPull * (m.p - pred) : m.p;
        t.vel = acquiring ? cv::Point2f{0, 0}
                          : tune.handVelocityKeep * t.vel + tune.handVelocityGain * ((t.pos - prev) / stepF);
        t.state = TrackState::Tracking;
        t.conf = std::clamp(m.ownFill * tune.handFillConfidence, 0.0f, 1.0f);
        // R1 follows the part's size: equivalent radius of its own skin (palm + finger bases).
        const float rMeas = std::sqrt(m.area / static_cast<float>(CV_PI));
        float rNew = acquiring ? rMeas : tune.handRadiusKeep * t.r + tune.handRadiusGain * rMeas;
        // Over the other forearm just after a crossing, part of the hand may lie under that forearm:
        // the R1 of what is left would shrink (26.7 -> 18.7 px on exposure-s2 cross_hands, the
        // calibrated floor) and narrow the search until the hand is left behind.
        if (moving && justCrossed) rNew = t.r;
        if (t.rCal > 0) rNew = std::clamp(rNew, tune.handRadiusMinCal * t.rCal, tune.handRadiusMaxCal * t.rCal);
        t.r = std::max(tune.minHandRadiusPx, rNew);
        if (!acquiring && t.calFrames < tune.calibrationFrames) {
            t.rCal = t.calFrames == 0 ? t.r : tune.calibrationKeep * t.rCal + tune.calibrationGain * t.r;
            ++t.calFrames;
        }
    }
    // Hand shape from the distribution of the hand's own contour cells.
    if (!ambiguous && !moving && !m.ownMask.empty()) {
        t.lastHist = maskShapeHistogram(m.ownMask);
        t.histValid = true;  // Tracker::calibrateShape may take it as a template
        // Finger reach, measured from the palm's inscribed disk away from the forearm.
        float reach = 0.0f;
        if (m.palmRadiusCells > 0.0f) {
            const cv::Point2f toArm = towardsForearm(h, face);
            const cv::Point2f pc((m.palmCentre.x + 0.5f - static_cast<float>(w.roi.x)) / w.cellX - 0.5f,
                                 (m.palmCentre.y + 0.5f - static_cast<float>(w.roi.y)) / w.cellY - 0.5f);
            cv::Point2f fingerSide;
            reach = fingerReach(m.ownMask, pc, m.palmRadiusCells, cv::Point2f(-toArm.x / w.cellX, -toArm.y / w.cellY),
                                &fingerSide);
            if (reach > 0.0f && t.r >= kFingerCellsMinRadiusPx)
                reach = reachWithFingerCells(reach, fingerCellShare(m.ownMask, w.core, pc, fingerSide));
        }
        const HandShape before = t.shape.hysteresis().shape();
        const HandShape now = t.shape.update(t.lastHist, reach);
        if (t.shape.hysteresis().changed() && before != HandShape::Unknown)
            events.push_back({h == 0 ? PartId::RightHand : PartId::LeftHand,
                              now == HandShape::Fist ? ShapeEvent::Kind::Press : ShapeEvent::Kind::Release,
                              framesSeen});
    } else {
        t.shape.updateUnknown();
        t.histValid = false;
    }
    if (!acquiring && !nearOther && !nearFace && t.state == TrackState::Tracking)
        followArmToItsEnd(img, h, t, o, face, skin);
}

// Beyond the paper, and after acquisition's rule: along a bare forearm the hand is the blob's end
// farthest from the elbow. Tracking alone loses that: on sleeve-short-s2 `hands_on_arms` (640x480)
// the left hand, moving inward along its own bare forearm, left its estimate on the elbow end, and
// on reach-s2 a hand stretched towards the camera was held on its forearm (cross_hands 640x480:
// 16.1 % median). So each frame a hand tracked clear of everything else is checked against its
// arm's far end on the skin nothing else explains, measured from its upper arm's elbow (not the
// shoulder: the sets' long sleeve ends at the elbow, so from the shoulder a raised forearm's far
// end is its elbow). The gates, each from a tuning clip that went wrong without it:
// - a hand's width at the new palm (skin-s2 `hands_on_arms`: the other hand, lost on a post, left
//   its forearm unmasked, and a blob's far end along it is a forearm's, narrow);
// - neither hand on static skin (skin-none-s4 `hands_on_arms`: the other hand, lost in the room,
//   no longer explained its own hand, and this one was moved onto it);
// - the chain is left to follow (Eq. 4 pulls it after the hand): started again straight, it ran
//   up the bare upper arm of sleeve-none-s3 `drive`, and the other hand resting there climbed it.
void HandTracker::checkArmEnds(const cv::Mat& img, const FaceTracker& faceTracker, const SkinModel& skin,
                               const StaticBackground& statics) {
    const FaceTrack& face = faceTracker.face();
    if (!face.active) return;
    const TrackerTuning& tune = tuning_;
    const int level = hd::skinLevel(settings_.skinThreshold);
    for (int h = 0; h < 2; ++h) {
        HandTrack& t = hands_[static_cast<std::size_t>(h)];
        const HandTrack& o = hands_[static_cast<std::size_t>(1 - h)];
        if (!t.active || t.state != TrackState::Tracking) continue;
        if (o.active && (dist(t.pos, o.pos) < tune.handsOverlapScale * (t.r + o.r) ||
                         nearRings(t.pos, o.rings, tune.onOtherArmR1 * t.r)))
            continue;
        if (dist(t.pos, face.pos) < face.r + tune.nearFaceR1 * t.r) continue;
        // Judged after the first hand's move, if it moved: the second hand sees where it is now.
        if (onStaticSkin(t, statics) || onStaticSkin(o, statics)) continue;
        const cv::Point2f elbow = upperArms_[static_cast<std::size_t>(h)].elbow;
        const float elbowMax = tune.forearmSideElbowMaxFaceR * face.r;
        if (dist(t.pos, elbow) > elbowMax) continue;
        const cv::Point2f shoulder = shoulderOf(face, h, settings_.mirrored, tune);
        // A hand's width: R1 alone is no measure of it here, since a hand held back on its bare
        // forearm has grown R1 with that forearm's skin (sleeve-short-s2 `hands_on_arms` 640x480:
        // R1 32 px, the calibrated 26.6, the drawn hand 20, and the palm at the arm's end failed).
        const float halfWidth = std::min(tune.elbowRunHandHalfWidthR1 * t.r, tune.armEndHandHalfWidthFaceR * face.r);
        const auto handHere = [&](cv::Point2f palm) {
            const cv::Point2f along = unit(palm - elbow);
            return handWideAt(img, skin, level, palm, cv::Point2f(-along.y, along.x), halfWidth);
        };
        // A bare arm first: where two bare forearms cross, the blob's far end stops at the other
        // arm (masked as the other hand's), the straight forearm runs on through it (TRACKER.md
        // addition 39).
        if (upperArms_[static_cast<std::size_t>(h)].bare) {
            const auto palm = straightForearmHand(img, skin, level, elbow, shoulder, t.r, face, o, tune);
            if (palm && dist(*palm, t.pos) > tune.armEndCheckMinMoveR1 * t.r &&
                dist(*palm, shoulder) > dist(t.pos, shoulder) &&
                !(o.active && dist(*palm, o.pos) < tune.handsOverlapScale * (t.r + o.r)) && handHere(*palm)) {
                t.pos = *palm;
                t.vel = {0, 0};
                continue;
            }
        }
        const auto palm = palmOfArm(img, face, skin, statics, h, h, t.pos);
        if (!palm || dist(*palm, t.pos) <= tune.armEndCheckMinMoveR1 * t.r) continue;
        if (o.active && nearRings(*palm, o.rings, t.r)) continue;
        if (dist(*palm, shoulder) <= dist(t.pos, shoulder)) continue;
        if (!handHere(*palm)) continue;
        t.pos = *palm;
        t.vel = {0, 0};
    }
}

std::optional<cv::Point2f> HandTracker::palmOfArm(const cv::Mat& img, const FaceTrack& face, const SkinModel& skin,
                                                  const StaticBackground& statics, int h, int keepHand,
                                                  cv::Point2f under) const {
    const TrackerTuning& tune = tuning_;
    const float r = hands_[static_cast<std::size_t>(h)].r;
    const cv::Point2f elbow = upperArms_[static_cast<std::size_t>(h)].elbow;
    // A forearm's reach about the elbow, and the hand's own disk at its edge.
    const float reach = tune.forearmSideElbowMaxFaceR * face.r;
    const float half = reach + r;
    const cv::Rect around(cvFloor(elbow.x - half), cvFloor(elbow.y - half), cvCeil(2 * half), cvCeil(2 * half));
    const UnexplainedSkin unexplained =
        unexplainedSkin(img, face, hands_, skin, hd::skinLevel(settings_.skinThreshold), r, upperArms_, statics, tune,
                        keepHand, around & cv::Rect(0, 0, img.cols, img.rows));
    const auto palm = palmAtArmEnd(unexplained, under, r, elbow, tune.maxArmBlobDisks, face, tune);
    if (!palm || dist(*palm, elbow) > reach) return std::nullopt;
    return palm;
}

// Beyond the paper. Two estimates that merged stay merged: both read the same blob (track(),
// nearOther), and neither hand is lost, so nothing searches for the other one. With bare
// forearms this is how a crossing ends on the tuning sets (reach-s2 `cross_hands`, 640x480: one
// estimate left on its own forearm, the other hand passed over it, and both then followed that
// hand for the rest of the clip while the other hand went unseen). A hand is where its arm ends,
// so after staleOverlapFrames each arm is followed from its elbow on the skin neither estimate
// explains: an arm that ends away from the pair is that hand's, and it starts again there. An arm
// whose hand is in the pair runs into the masked pair and ends beside it; a sleeved forearm
// gives no blob at the elbow, and nothing moves.
void HandTracker::separateStaleOverlap(const cv::Mat& img, const FaceTracker& faceTracker, const SkinModel& skin,
                                       const StaticBackground& statics) {
    const FaceTrack& face = faceTracker.face();
    const TrackerTuning& tune = tuning_;
    HandTrack &a = hands_[0], &b = hands_[1];
    if (!face.active || !a.active || !b.active || dist(a.pos, b.pos) >= tune.handsOverlapScale * (a.r + b.r) ||
        std::min(a.overlapFrames, b.overlapFrames) < tune.staleOverlapFrames || onStaticSkin(a, statics))
        return;
    for (int h = 0; h < 2; ++h) {
        const HandTrack& t = hands_[static_cast<std::size_t>(h)];
        const cv::Point2f elbow = upperArms_[static_cast<std::size_t>(h)].elbow;
        const auto palm = palmOfArm(img, face, skin, statics, h, -1, elbow);
        if (!palm || dist(*palm, t.pos) <= tune.armEndCheckMinMoveR1 * t.r) continue;
        const cv::Point2f shoulder = shoulderOf(face, h, settings_.mirrored, tune);
        if (dist(*palm, shoulder) <= dist(elbow, shoulder)) continue;
        start(h, *palm, elbow, t.rCal > 0 ? t.rCal : t.r);
        return;  // the other hand is the one in the pair
    }
}

// The chain's first ring says where the forearm leaves the hand only when the chain saw the
// forearm at its last fit. Under a sleeve, or pointing at the camera, it keeps the direction it
// was started with (down and out), which for a fist held on the wheel was often the wrong side:
// the wrist then counted as fingers (TRACKER.md addition 28). The forearm leads to the elbow, so
// the upper arm's elbow (BodyAnchors, from the face) gives the side instead, where it can be this
// hand's elbow: BodyAnchors' upper arm hangs, and a hand raised to the face or reaching forward
// is out of a forearm's reach of a hanging elbow.
cv::Point2f HandTracker::towardsForearm(int h, const FaceTrack& face) const {
    const HandTrack& t = hands_[static_cast<std::size_t>(h)];
    const cv::Point2f toRing = t.rings.empty() ? cv::Point2f(0, 1) : cv::Point2f{t.rings[0].x, t.rings[0].y} - t.pos;
    if (t.chainMass > tuning_.minForearmMassR2 || !face.active) return toRing;
    const cv::Point2f toElbow = upperArms_[static_cast<std::size_t>(h)].elbow - t.pos;
    const float d = length(toElbow.x, toElbow.y);
    return d > t.r && d <= tuning_.forearmSideElbowMaxFaceR * face.r ? toElbow : toRing;
}

// Beyond the paper: a hand is where its arm ends. An estimate that slid back onto its own
// forearm (a hand crossing the other forearm, Fig. 7, 1-b) sits on skin that runs on, away from
// its chain, across the other forearm to the real hand. When that run is longer than any
// finger reaches (armEndRunR1), the hand is moved to its end. The run is sampled along a line in
// the frame, three samples across, and must not reach the face, the neck or the other hand (skin
// too), leave the frame (but see below) or run out of the search.
//
// The hand is the end of the arm away from its shoulder (BodyAnchors), so with a face a move may
// not bring the hand nearer its shoulder (beyond armEndShoulderSlackR1), and the run back through
// the chain is tried as well: a chain started the wrong way (a forearm pointing at the camera
// shows no direction) slips past a hand that then reaches down, and the estimate climbs the bare
// forearm behind it. That run counts only when the run ahead led to the shoulder and the run
// back goes on to the frame's bottom edge: the lowered hand is cut by it, its centre about R1
// inside.
std::optional<float> HandTracker::armRunEnd(const cv::Mat& img, const HandTrack& t, const HandTrack& o,
                                            const FaceTrack& face, const SkinModel& skin, cv::Point2f u,
                                            bool edgeEnds, bool* endedAtUpperArm) const {
    if (endedAtUpperArm) *endedAtUpperArm = false;
    const TrackerTuning& tune = tuning_;
    const cv::Point2f n(-u.y, u.x);
    const float step = tune.armEndStepR1 * t.r;
    const int steps = static_cast<int>(tune.armEndSearchR1 / tune.armEndStepR1);
    cv::Mat samples(1, 3 * steps, CV_8UC3, cv::Scalar(0, 0, 0));
    std::vector<bool> usable(static_cast<std::size_t>(steps), false), onUpperArm(static_cast<std::size_t>(steps), false),
        belowFrame(static_cast<std::size_t>(steps), false);
    for (int s = 0; s < steps; ++s) {
        const cv::Point2f q = t.pos + u * (step * static_cast<float>(s + 1));
        bool ok = true;
        for (int a = -1; a <= 1; ++a) {
            const cv::Point2f p = q + n * (tune.armEndAcrossR1 * t.r * static_cast<float>(a));
            const int x = cvRound(p.x), y = cvRound(p.y);
            if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) {
                ok = false;
                if (y >= img.rows) belowFrame[static_cast<std::size_t>(s)] = true;
                continue;
            }
            samples.at<cv::Vec3b>(0, 3 * s + a + 1) = img.at<cv::Vec3b>(y, x);
        }
        if (onFaceOrNeck(q, face, tune.armEndFaceStopFaceR, tune.armEndNeckHalfWidthFaceR, tune.armEndNeckDepthFaceR))
            ok = false;
        if (o.active && dist(q, o.pos) < tune.armEndOtherHandStopR1 * o.r) ok = false;
        usable[static_cast<std::size_t>(s)] = ok;
        // A bare upper arm is not this hand's run: the run ends where it starts.
        for (const UpperArm& arm : upperArms_)
            if (arm.bare && arm.competitor().dist2(q) < arm.radius * arm.radius)
                onUpperArm[static_cast<std::size_t>(s)] = true;
    }
    cv::Mat ycc;
    cv::cvtColor(samples, ycc, cv::COLOR_BGR2YCrCb);
    const int level = hd::skinLevel(settings_.skinThreshold);
    int run = 0;
    bool atEdge = false;
    for (int s = 0; s < steps; ++s) {
        const std::size_t i = static_cast<std::size_t>(s);
        if (!usable[i]) {
            // Skin down to the frame's bottom edge: a lowered hand cut by it (the sides and the
            // top: more often the room's skin-coloured things). Anything else stopped the run: no
            // decision.
            if (!(edgeEnds && belowFrame[i])) return std::nullopt;
            atEdge = true;
            break;
        }
        int skinCount = 0;
        for (int a = 0; a < 3; ++a) {
            const cv::Vec3b c = ycc.at<cv::Vec3b>(0, 3 * s + a);
            skinCount += skin.probability(c[0], c[1], c[2]) > level;
        }
        if (onUpperArm[i]) {
            if (endedAtUpperArm) *endedAtUpperArm = true;
            break;
        }
        if (skinCount < tune.armEndMinSkinSamples) break;
        run = s + 1;
    }
    // Ended where it had to (at the edge, or before it when an edge was not asked for), and not
    // run on out of the search: no clear end otherwise.
    if (atEdge != edgeEnds || run == steps) return std::nullopt;
    const float reach = step * static_cast<float>(run);
    if (reach < tune.armEndRunR1 * t.r) return std::nullopt;
    // The run ends at the finger tips or the knuckles: the palm is about one R1 back.
    return reach - t.r;
}

void HandTracker::followArmToItsEnd(const cv::Mat& img, int h, HandTrack& t, const HandTrack& o,
                                    const FaceTrack& face, const SkinModel& skin) const {
    if (t.rings.empty()) return;
    const cv::Point2f u = unit(t.pos - cv::Point2f{t.rings[0].x, t.rings[0].y});
    if (!(std::abs(u.x) + std::abs(u.y) > 0.0f)) return;
    bool aheadAtUpperArm = false;
    const auto ahead = armRunEnd(img, t, o, face, skin, u, false, &aheadAtUpperArm);
    const cv::Point2f shoulder = face.active ? shoulderOf(face, h, settings_.mirrored, tuning_) : cv::Point2f{};
    if (!ahead && moveFromElbowToHand(img, t, o, face, skin, u, shoulder)) return;
    if (!ahead && !aheadAtUpperArm) return;
    const auto nearerShoulder = [&](cv::Point2f p) {
        return face.active && dist(p, shoulder) < dist(t.pos, shoulder) - tuning_.armEndShoulderSlackR1 * t.r;
    };
    if (ahead && !nearerShoulder(t.pos + u * *ahead)) {
        t.pos += u * *ahead;
        t.vel = {0, 0};
        return;
    }
    // The run ahead was long and led to the shoulder, or ran into a bare upper arm: the estimate
    // is in the middle of a bare arm, and the run back through the chain may end at the hand.
    // (Without that, skin down to the bottom edge is as likely a forearm whose elbow is out of the
    // picture.) The upper arm: one hidden behind the hands stays bare (findUpperArms), and the run
    // ahead then stops at it instead of climbing it to the shoulder.
    const auto back = armRunEnd(img, t, o, face, skin, -u, true);
    if (back && !nearerShoulder(t.pos - u * *back)) {
        t.pos -= u * *back;
        t.vel = {0, 0};
    }
}

// Found on the tuning set sleeve-short-s2 (`drive`, the left hand lowered from the raised pedal
// zone): a hand that drops past its elbow moves towards its own chain, which hung below it; Eq. 4
// pushes the rings on ahead of the hand, they take its skin, and the estimate stays behind on the
// elbow, 30-50 px above the hand, for seconds. The run ahead (away from the chain) then climbs the
// upper arm, or stops at the sleeve, and gives no end. An elbow stays within an upper arm's length
// of its shoulder, so an estimate there whose skin runs on down through the chain to where no
// elbow reaches is the elbow, and the run's end is the hand. The chain then starts again from the
// hand towards the old estimate: left as it was, it lies on the hand and takes it again.
// (`TrackerDrawn.FollowsSteeringCircle`'s drawn forearms, longer than a person's, end at a cuff
// farther from the shoulder than an elbow reaches: the hand's width tells them apart.)
bool HandTracker::moveFromElbowToHand(const cv::Mat& img, HandTrack& t, const HandTrack& o, const FaceTrack& face,
                                      const SkinModel& skin, cv::Point2f u, cv::Point2f shoulder) const {
    if (!face.active || t.rings.empty() || -u.y < tuning_.elbowRunMinDown) return false;
    const float elbowReach = tuning_.elbowReachUpperArms * tuning_.upperArmFaceR * face.r;
    if (dist(t.pos, shoulder) > elbowReach) return false;
    const auto back = armRunEnd(img, t, o, face, skin, -u, false);
    if (!back) return false;
    const cv::Point2f hand = t.pos - u * *back;
    if (dist(hand, shoulder) <= elbowReach) return false;
    // A run that ends at a sleeve's cuff ends on the forearm, narrower than a hand.
    if (!handWideAt(img, skin, hd::skinLevel(settings_.skinThreshold), hand, cv::Point2f(-u.y, u.x),
                    tuning_.elbowRunHandHalfWidthR1 * t.r))
        return false;
    // Not along the other forearm (a hand piled on it, Fig. 7, 2-a: its own forearm runs on past
    // the other's).
    if (o.active) {
        constexpr int kChecks = 4;
        for (int k = 0; k <= kChecks; ++k) {
            const cv::Point2f q = t.pos + (hand - t.pos) * (static_cast<float>(k) / static_cast<float>(kChecks));
            if (nearRings(q, o.rings, tuning_.elbowRunOtherArmClearR1 * t.r)) return false;
        }
    }
    const cv::Point2f elbow = t.pos;
    t.pos = hand;
    t.vel = {0, 0};
    t.rings = straightChain(hand, t.r, elbow, static_cast<int>(t.rings.size()), t.rings[0].radius);
    t.elbow = cv::Point2f{t.rings.back().x, t.rings.back().y};
    return true;
}

// ---------------------------------------------------------------------------------------------
// Forearm chain
// ---------------------------------------------------------------------------------------------

void HandTracker::trackChain(const cv::Mat& img, int h, const FaceTracker& face, const SkinModel& skin) {
    HandTrack& t = hands_[static_cast<std::size_t>(h)];
    const HandTrack& o = hands_[static_cast<std::size_t>(1 - h)];
    keepMotionPatch(img, t, o, tuning_);
    if (!t.active || t.rings.empty()) return;
    // The cells the forearm must not take: the hand's own disk (a little larger), the other hand
    // and its forearm, the face and the neck.
    std::vector<Competitor> others;
    others.push_back({t.pos, tuning_.forearmHandExclusionR1 * t.r});
    if (o.active) {
        others.push_back({o.pos, o.r});
        appendForearm(others, o);
    }
    face.appendCompetitors(others);
    for (const UpperArm& arm : upperArms_)
        if (arm.bare) others.push_back(arm.competitor());
    fitForearm(img, t, others, skin, hd::skinLevel(settings_.skinThreshold), forearmWindow_, tuning_);
}

}  // namespace hd
