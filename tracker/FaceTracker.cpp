#include "tracker/FaceTracker.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "tracker/Centroid.h"
#include "tracker/FaceAcquisition.h"
#include "tracker/PointMath.h"

namespace hd {

namespace {

// How a face candidate is verified, from the tuning's verify... fields.
FaceVerifyParams faceVerifyParams(const TrackerTuning& t) {
    return {t.verifyFaceWidthPx,  t.verifyScaleStep,     t.verifyScales,
            t.verifyPaddingSides, t.verifyMinNeighbours, t.verifyMinWidthShare};
}

// Before any detection: far enough back that the first frame runs the detector.
constexpr std::int64_t kDetectorNeverRan = -1000000;

// Roll from the eye line: the non-skin cells (eyes, brows) of the face's upper half form a
// left and a right cluster; the line through their centroids turns with the head. Its angle is
// far less biased than the blob's axis, which the neck, the ears and the hair line all pull
// towards upright. Cells are split in face coordinates of the previous roll.
std::optional<float> eyeLineRoll(const SearchWindow& w, cv::Point2f centre, float r, float rollPrevDeg,
                                 const TrackerTuning& tuning) {
    if (!w.valid()) return std::nullopt;
    const float t = rollPrevDeg * static_cast<float>(CV_PI) / 180.0f;
    // Image -> face coordinates (u right, v down, upright): rotate by +roll (y down flips the sense).
    const float c = std::cos(t), sn = std::sin(t);
    CentroidAccumulator left, right;
    for (int j = 0; j < w.skin.rows; ++j) {
        const std::uint8_t* sk = w.skin.ptr<std::uint8_t>(j);
        for (int i = 0; i < w.skin.cols; ++i) {
            if (sk[i]) continue;
            const float dx = w.fx(i) - centre.x, dy = w.fy(j) - centre.y;
            const float u = c * dx - sn * dy;
            const float v = sn * dx + c * dy;
            if (v < -tuning.eyeBandTopFaceR * r || v > tuning.eyeBandBottomFaceR * r) continue;
            const float au = std::abs(u);
            if (au < tuning.eyeMinOffsetFaceR * r || au > tuning.eyeMaxOffsetFaceR * r) continue;
            (u < 0 ? left : right).add(w.fx(i), w.fy(j));
        }
    }
    const Centroid l = left.result(), rr = right.result();
    if (l.mass < tuning.minEyeCells || rr.mass < tuning.minEyeCells) return std::nullopt;
    // Balanced clusters only: a hand or hair covering one eye would tilt the line.
    if (l.mass > tuning.maxEyeClusterRatio * rr.mass || rr.mass > tuning.maxEyeClusterRatio * l.mass)
        return std::nullopt;
    const cv::Point2f d = rr.p - l.p;
    if (length(d.x, d.y) < tuning.minEyeSpacingFaceR * r) return std::nullopt;
    return static_cast<float>(std::atan2(-d.y, d.x) * 180.0 / CV_PI);
}

}  // namespace

FaceTracker::FaceTracker(const TrackerSettings& settings, const TrackerTuning& tuning)
    : settings_(settings),
      tuning_(tuning),
      detector_(settings.faceCascadePath, settings.detectorWidth),
      lastDetectorFrame_(kDetectorNeverRan) {}

void FaceTracker::reset() {
    face_ = FaceTrack{};
    lastDetectorFrame_ = kDetectorNeverRan;
}

void FaceTracker::start(cv::Point2f centre, float radius) {
    face_ = FaceTrack{};
    face_.active = true;
    face_.state = TrackState::Tracking;
    face_.pos = centre;
    face_.r = radius;
    face_.rStart = radius;
    face_.rCal = 0;
    face_.conf = tuning_.startConfidence;
}

bool FaceTracker::acquire(const cv::Mat& img, const FrameClock& clock, std::int64_t framesSeen, SkinModel& skin,
                          const HandPair& hands) {
    const TrackerTuning& tune = tuning_;
    if (clock.now() - lastDetectorFrame_ < settings_.detectorRetryFrames && framesSeen > 1) return false;
    lastDetectorFrame_ = clock.now();
    std::optional<cv::Rect> rect = detector_.detect(img);
    bool fromHaar = rect.has_value();
    if (rect && !detector_.lastFromReducedScan()) {
        // A face the full-frame scan found where the reduced one saw none: the skin blob that
        // agrees with it gives the rectangle, as a verified candidate does below.
        for (const cv::Rect& c :
             faceCandidatesFromSkin(img, skin, skinLevel(settings_.skinThreshold), hands, tune))
            if (c.contains(cv::Point(rect->x + rect->width / 2, rect->y + rect->height / 2)) &&
                blobAgreesWithFace(c, *rect, tune)) {
                rect = c;
                fromHaar = false;
                break;
            }
    }
    if (!rect) {
        // The skin fallback only proposes: a skin-coloured wall, a poster or a fruit bowl gives
        // blobs of a face's size too. A candidate is taken only when the cascade, run on it at its
        // own scale, finds a face there (its rectangle is then the face's), or, where no cascade
        // confirms, when rows of it cross two eyes. Otherwise: no face this time.
        const int level = skinLevel(settings_.skinThreshold);
        const std::vector<cv::Rect> candidates = faceCandidatesFromSkin(img, skin, level, hands, tune);
        const FaceVerifyParams verifyParams = faceVerifyParams(tune);
        for (const cv::Rect& c : candidates)
            if (auto v = detector_.verify(img, c, verifyParams)) {
                const bool agrees = blobAgreesWithFace(c, *v, tune);
                rect = agrees ? c : *v;
                fromHaar = !agrees;
                break;
            }
        if (!rect)
            for (const cv::Rect& c : candidates)
                if (hasEyeFeatures(img, c, tune)) {
                    rect = c;
                    break;
                }
    }
    if (!rect || rect->width < tune.minFaceSidePx || rect->height < tune.minFaceSidePx) return false;
    // The skin model comes from the inner face (cheeks, forehead, nose): the central part of
    // the detected rectangle, away from hair and background.
    const cv::Rect inner(rect->x + rect->width / 4,
                         rect->y + rect->height / 4 + (fromHaar ? 0 : rect->height / tune.fallbackSkinOffsetDivisor),
                         rect->width / 2, rect->height / 2);
    if (!skin.learn(img, inner)) return false;
    {
        const int gw = tune.reducedFrameWidthCells;
        const cv::Mat ycc = reducedYCrCb(img, gw, tune);
        learnBackground(skin, ycc, static_cast<float>(img.cols) / static_cast<float>(gw),
                        static_cast<float>(img.rows) / static_cast<float>(ycc.rows), &*rect, hands, tune);
    }
    const float r =
        0.5f * static_cast<float>(std::sqrt(rect->width * (fromHaar ? rect->width * tune.haarRadiusAspect
                                                                    : rect->height * tune.fallbackRadiusAspect)));
    start({static_cast<float>(rect->x) + 0.5f * static_cast<float>(rect->width),
           static_cast<float>(rect->y) +
               0.5f * static_cast<float>(rect->height) * (fromHaar ? 1.0f : tune.fallbackCentreHalfHeights)},
          std::max(tune.minFaceRadiusPx, r));
    face_.fromCascade = fromHaar;
    face_.anchor = face_.pos;
    // Settle on the skin blob before the hands are searched for.
    for (int k = 0; k < tune.faceSettlePasses; ++k) track(img, true, clock, skin, hands);
    return face_.active;
}

void FaceTracker::appendCompetitors(std::vector<Competitor>& c) const {
    if (!face_.active) return;
    const TrackerTuning& tune = tuning_;
    c.push_back({face_.pos, face_.r});
    // The neck runs down the face's axis, so it turns with the roll.
    const float a = face_.roll * static_cast<float>(CV_PI) / 180.0f;
    const cv::Point2f down(-std::sin(a), std::cos(a));
    c.push_back({face_.pos + down * (tune.neckTopFaceR * face_.r), tune.neckRadiusFaceR * face_.r,
                 face_.pos + down * (tune.neckBottomFaceR * face_.r)});
}

void FaceTracker::track(const cv::Mat& img, bool acquiring, const FrameClock& clock, SkinModel& skin,
                        const HandPair& hands) {
    if (!face_.active) return;
    const TrackerTuning& tune = tuning_;
    FaceTrack& face = face_;
    const int step = clock.step();  // nominal frames since the last frame
    const float stepF = static_cast<float>(step);
    const cv::Point2f pred = face.pos + face.vel * stepF;
    SearchWindow& w = window_;
    sampleWindow(w, img, skin, pred, settings_.faceWindowScale * face.r, settings_.gridSize,
                 skinLevel(settings_.skinThreshold), Edges::None, tune);
    std::vector<Competitor> others;
    bool handOver = false;
    for (const HandTrack& h : hands)
        if (h.active) {
            others.push_back({h.pos, h.r});
            if (dist(h.pos, pred) < face.r + tune.handOverFaceR1 * h.r) handOver = true;
        }
    const Measurement m =
        measurePart(w, pred, face.r, tune.faceMeasureFaceR, others, tune.faceColorWeight, tune.faceEdgeWeight,
                    acquiring ? tune.faceAcquireIterations : tune.faceTrackIterations, false, tune);
    if (!m.valid || m.area < tune.minFaceAreaDisks * static_cast<float>(CV_PI) * face.r * face.r) {
        face.vel = decayed(face.vel, tune.faceMissVelocityKeep, step);
        face.missFrames += step;
        if (face.missFrames > settings_.maxOccludedFrames || acquiring) {
            face = FaceTrack{};
            return;
        }
        face.state = TrackState::Occluded;
        face.conf = tune.faceOccludedConfidence;
        return;
    }
    face.missFrames = 0;
    if (handOver && !acquiring) {
        // A hand in front of the face: hold the face still (faces move slowly) rather than let
        // the hand's skin drag it; keep the roll.
        face.vel = {0, 0};
        face.state = TrackState::Occluded;
        face.conf = tune.faceHandOverConfidence;
        return;
    }
    const cv::Point2f prev = face.pos;
    face.pos = m.p;
    if (face.fromCascade) {
        // On a leash to where the cascade last saw the face (see the re-verification below).
        const cv::Point2f d = face.pos - face.anchor;
        const float len = length(d.x, d.y), leash = tune.faceLeashFaceR * face.r;
        if (len > leash) face.pos = face.anchor + d * (leash / len);
    }
    face.vel = acquiring ? cv::Point2f{0, 0}
                         : tune.faceVelocityKeep * face.vel +
                               tune.faceVelocityGain * ((face.pos - prev) / stepF) * tune.faceVelocityScale;
    // Equivalent radius from the second moments (robust to the holes of eyes and mouth): a uniform
    // ellipse with semi-axes a, b has variances a^2/4, b^2/4, so sqrt(ab) = 2 (l1 l2)^(1/4).
    const double det = std::max(0.0, m.mu20 * m.mu02 - m.mu11 * m.mu11);
    const float rMeas = static_cast<float>(2.0 * std::pow(det, 0.25));
    if (rMeas > tune.minFaceRadiusMeasurePx && std::isfinite(rMeas))
        face.r = acquiring ? rMeas : tune.faceRadiusKeep * face.r + tune.faceRadiusGain * rMeas;
    // Bounded by the detection and by the frame: skin chroma leaking into the background must not
    // grow the face without end.
    face.r = std::clamp(face.r, tune.faceRadiusMinStart * face.rStart,
                        std::min((face.fromCascade ? tune.faceRadiusMaxCascade : tune.faceRadiusMaxStart) * face.rStart,
                                 tune.faceRadiusMaxFrameSide * static_cast<float>(std::min(img.cols, img.rows))));
    // Roll: the eye line when both eyes are seen, else the blob's major axis; either refused when
    // it jumps. The eyes are looked for about the face's centre; for a face the cascade keeps on a
    // leash, about where the cascade saw it: the colour centre sits towards the skin-coloured
    // patch that pulls it (tuning set skin-none-s4, 640x480: 20 px off the face; the eye line about
    // it gave rolls 7-10 degrees off in every scenario, about the cascade's centre 0.2-3.3).
    const cv::Point2f eyesAbout = face.fromCascade ? face.anchor : face.pos;
    const auto jumps = [&](float r) {
        return !acquiring && std::abs(angleDiffDeg(r, face.roll)) > tune.maxRollJumpDeg;
    };
    std::optional<float> roll = eyeLineRoll(w, eyesAbout, face.r, face.roll, tune);
    if (roll && jumps(*roll)) roll.reset();
    if (!roll && elongation(m.mu20, m.mu02, m.mu11) > tune.minRollElongation) {
        // A face is taller than it is wide: a blob whose long axis lies near the horizontal is the
        // face merged with skin-coloured background beside it, not a head rolled that far. (Nor is
        // an axis that jumps: a hand over the face that its estimate had not followed made
        // skin-none-s4 `hands_over_face`, 320x240, an axis 41 degrees off at once; the estimate
        // then beside the face kept that roll for the 300 frames left.)
        const float axis = uprightRollDeg(m.mu20, m.mu02, m.mu11);
        if (std::abs(axis) <= tune.maxAxisRollDeg && !jumps(axis)) roll = axis;
    }
    if (roll) face.roll = acquiring ? *roll : face.roll + tune.rollGain * angleDiffDeg(*roll, face.roll);
    if (face.calFrames < tune.calibrationFrames && !acquiring) {
        face.rCal = face.calFrames == 0 ? face.r : tune.calibrationKeep * face.rCal + tune.calibrationGain * face.r;
        ++face.calFrames;
    }
    face.state = TrackState::Tracking;
    face.conf = std::clamp(m.ownFill * tune.faceFillConfidence, 0.0f, 1.0f);
    // A face started from the cascade because its skin blob ran into a skin-coloured patch beside
    // it: colour alone lets the patch pull it sideways, so every faceReverifyFrames the cascade
    // looks again at the face's own scale (a millisecond or two a look; only for such faces) and
    // the centre goes back to the face it finds. Upright first, then turned either way: a rolled
    // head is no frontal face upright, and without the turned looks its centre was left on the
    // leash while the head moved (skin-s2 `head_roll`, 640x480: 30-90 px off the face).
    if (face.fromCascade && !acquiring && clock.reached(tune.faceReverifyFrames)) {
        const float side = tune.faceReverifySideFaceR * face.r;
        const cv::Rect around(static_cast<int>(face.pos.x - 0.5f * side), static_cast<int>(face.pos.y - 0.5f * side),
                              static_cast<int>(side), static_cast<int>(side));
        const FaceVerifyParams p = faceVerifyParams(tune);
        std::optional<cv::Rect> v = detector_.verify(img, around, p);
        for (const double turn : {tune.faceReverifyTurnDeg, -tune.faceReverifyTurnDeg})
            if (!v) v = detector_.verify(img, around, p, turn);
        if (v) {
            face.anchor = {static_cast<float>(v->x) + 0.5f * static_cast<float>(v->width),
                           static_cast<float>(v->y) + 0.5f * static_cast<float>(v->height)};
            face.pos = face.anchor;
        }
    }
    // Slow adaptation of the skin model to lighting, from the inner face only.
    if (!acquiring && settings_.skinAdaptRate > 0 && clock.reached(settings_.skinAdaptFrames) && w.valid()) {
        cv::Mat inner = cv::Mat::zeros(w.ycc.size(), CV_8UC1);
        const cv::Point c(static_cast<int>((face.pos.x - static_cast<float>(w.roi.x)) / w.cellX),
                          static_cast<int>((face.pos.y - static_cast<float>(w.roi.y)) / w.cellY));
        cv::circle(inner, c, std::max(1, static_cast<int>(tune.skinAdaptFaceR * face.r / w.cellX)), 255, cv::FILLED);
        skin.adaptFromYCrCb(w.ycc, inner, settings_.skinAdaptRate);
    }
}

}  // namespace hd
