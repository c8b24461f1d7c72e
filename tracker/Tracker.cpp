#include "tracker/Tracker.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "tracker/Centroid.h"
#include "tracker/FaceTracker.h"
#include "tracker/FrameClock.h"
#include "tracker/HandIdentity.h"
#include "tracker/HandTracker.h"
#include "tracker/OpenCvError.h"
#include "tracker/SearchWindow.h"
#include "tracker/SkinModel.h"
#include "tracker/StaticBackground.h"
#include "tracker/TrackerTuning.h"

// The per-frame order, and where each step lives:
//   input checks and conversion  (here)
//   nominal frames elapsed       FrameClock (from the frame's timestamp)
//   face: acquire or track       FaceTracker (FaceAcquisition for the fallback and background)
//   hands: track each            HandTracker (PartMeasurement, HandMotion, the arm-end rule)
//   forearm chains               HandTracker::trackChain -> ChainModel (Eq. 4, rigid forearm)
//   overlaps and elbow anchors   HandIdentity
//   hands on static skin dropped StaticBackground (here: dropHandsOnStaticSkin)
//   hands: acquire the missing   HandTracker::acquire (HandAcquisition, static skin left out)
//   static background learnt     StaticBackground::update (every few nominal frames)
// Every tuning number is a field of TrackerTuning.

namespace hd {

namespace {

TrackerSettings sanitise(TrackerSettings st) {
    const TrackerSettings defaults;
    st.gridSize = std::clamp(st.gridSize, 16, 128);
    st.ringsPerArm = std::clamp(st.ringsPerArm, 0, 8);
    st.detectorRetryFrames = std::max(1, st.detectorRetryFrames);
    st.skinAdaptFrames = std::max(1, st.skinAdaptFrames);
    st.maxOccludedFrames = std::max(1, st.maxOccludedFrames);
    auto finiteOr = [](float v, float d) { return std::isfinite(v) ? v : d; };
    st.handWindowScale = std::clamp(finiteOr(st.handWindowScale, defaults.handWindowScale), 1.5f, 6.0f);
    st.faceWindowScale = std::clamp(finiteOr(st.faceWindowScale, defaults.faceWindowScale), 1.2f, 4.0f);
    st.colorWeight = std::max(0.0f, finiteOr(st.colorWeight, defaults.colorWeight));
    st.edgeWeight = std::max(0.0f, finiteOr(st.edgeWeight, defaults.edgeWeight));
    st.palmWeight = std::clamp(finiteOr(st.palmWeight, defaults.palmWeight), 0.0f, 100.0f);
    st.ringRadiusScale = std::clamp(finiteOr(st.ringRadiusScale, defaults.ringRadiusScale), 0.2f, 1.5f);
    st.skinThreshold = std::clamp(finiteOr(st.skinThreshold, defaults.skinThreshold), 0.01f, 0.99f);
    st.skinAdaptRate = std::clamp(finiteOr(st.skinAdaptRate, defaults.skinAdaptRate), 0.0f, 1.0f);
    return st;
}

}  // namespace

struct Tracker::Impl {
    const TrackerSettings settings;
    const TrackerTuning tuning;
    SkinModel skin;
    FaceTracker face;
    HandTracker hands;
    HandIdentity identity;
    StaticBackground statics{tuning};
    std::array<int, 2> onStaticFrames{0, 0};  ///< nominal frames each hand has lain on static cells
    std::vector<ShapeEvent> events;
    std::string inputMsg;
    std::int64_t framesSeen = 0;
    FrameClock clock{tuning.nominalFrameRateHz};  ///< nominal frames, from the frames' timestamps
    cv::Mat bgr;                                  ///< the converted frame when the input is not 8UC3
    cv::Size frameSize;

    explicit Impl(const TrackerSettings& st)
        : settings(sanitise(st)), face(settings, tuning), hands(settings, tuning), identity(tuning) {}

    void resetAll() {
        skin.resetToPrior();
        face.reset();
        hands.reset();
        events.clear();
        identity.reset();
        statics.reset();
        onStaticFrames = {0, 0};
    }

    // Checks and converts the input to 8-bit BGR; nullptr (with inputMsg) when it is unusable.
    const cv::Mat* prepare(const cv::Mat& frame) {
        inputMsg.clear();
        if (frame.empty()) {
            inputMsg = "tracker: empty frame (expected an 8-bit BGR image)";
            return nullptr;
        }
        const int minSide = tuning.minFrameSidePx;
        if (frame.dims != 2 || frame.cols < minSide || frame.rows < minSide) {
            inputMsg = "tracker: frame too small (" + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                       "; expected at least " + std::to_string(minSide) + "x" + std::to_string(minSide) + ")";
            return nullptr;
        }
        const int ch = frame.channels();
        if (ch != 1 && ch != 3 && ch != 4) {
            inputMsg = "tracker: frame with " + std::to_string(ch) + " channels (expected 1, 3 or 4)";
            return nullptr;
        }
        try {
            const cv::Mat* src = &frame;
            cv::Mat eight;
            if (frame.depth() != CV_8U) {
                double scale = 1.0;
                if (frame.depth() == CV_16U) scale = 1.0 / 257.0;
                if (frame.depth() == CV_32F || frame.depth() == CV_64F) scale = 255.0;
                frame.convertTo(eight, CV_8U, scale);
                src = &eight;
            }
            if (ch == 3) {
                if (src == &frame) return &frame;
                bgr = eight;
            } else if (ch == 4) {
                cv::cvtColor(*src, bgr, cv::COLOR_BGRA2BGR);
            } else {
                // Grey carries no chroma: skin cannot be found, the parts will be reported Lost.
                cv::cvtColor(*src, bgr, cv::COLOR_GRAY2BGR);
                inputMsg = "tracker: grey frame (no colour: skin cannot be detected)";
            }
            return &bgr;
        } catch (const cv::Exception& e) {
            inputMsg = std::string("tracker: cannot convert frame: ") + openCvErrorText(e);
            return nullptr;
        }
    }

    MotionFrame run(const cv::Mat& frame, std::int64_t frameIndex, double timeS) {
        events.clear();
        MotionFrame out;
        out.frameIndex = frameIndex;
        out.timeS = std::isfinite(timeS) ? timeS : 0.0;
        for (PartId id : kAllParts) out[id].part = id;
        const cv::Mat* imgp = prepare(frame);
        ++framesSeen;
        const int step = clock.advance(timeS);
        if (!imgp) {
            markAllLost(out);
            return out;
        }
        const cv::Mat& img = *imgp;
        if (frameSize != img.size()) {
            // A new resolution: positions are meaningless in the new frame. Start again but keep
            // the skin model (the person did not change).
            const bool keepSkin = skin.learned();
            SkinModel kept = skin;
            resetAll();
            if (keepSkin) skin = kept;
            frameSize = img.size();
        }
        try {
            if (!face.active())
                face.acquire(img, clock, framesSeen, skin, hands.hands());
            else
                face.track(img, false, clock, skin, hands.hands());
            for (int h = 0; h < 2; ++h) hands.track(img, h, false, face, skin, framesSeen, step, events);
            hands.separateStaleOverlap(img, face, skin, statics);
            hands.checkArmEnds(img, face, skin, statics);
            for (int h = 0; h < 2; ++h) hands.trackChain(img, h, face, skin);
            identity.update(hands.hands(), step);
            dropHandsOnStaticSkin(step);
            hands.acquire(img, face, skin, statics, framesSeen, step, events);
            statics.update(img, step);
            if (!face.active()) hands.deactivateAll();
        } catch (const cv::Exception& e) {
            inputMsg = std::string("tracker: OpenCV error, parts reset: ") + openCvErrorText(e);
            resetAll();
        }
        fill(out);
        return out;
    }

    // A hand that lies on skin that never moves (a skin-coloured wall, taken at acquisition or
    // slid onto past the face) is suspect: one whose disk is static and which is surrounded by
    // static skin (a hand at rest has its sleeve, its forearm and the room around it; a wall's
    // patch surrounds what lies on it) is dropped after a while and searched for again, the
    // static cells left out.
    void dropHandsOnStaticSkin(int step) {
        for (std::size_t h = 0; h < 2; ++h) {
            HandTrack& t = hands.hands()[h];
            const bool onStatic =
                t.active && statics.diskOnStatic(t.pos, t.r) &&
                statics.staticSkinShare(t.pos, tuning.staticRingInnerR1 * t.r, tuning.staticRingOuterR1 * t.r, skin,
                                        skinLevel(settings.skinThreshold)) >= tuning.staticRingSkinShare;
            onStaticFrames[h] = onStatic ? onStaticFrames[h] + step : 0;
            if (onStaticFrames[h] > tuning.staticSuspectFrames) {
                t.active = false;
                t.state = TrackState::Lost;
                t.rings.clear();
                onStaticFrames[h] = 0;
            }
        }
    }

    static void markAllLost(MotionFrame& out) {
        for (PartId id : kAllParts) {
            out[id].state = TrackState::Lost;
            out[id].confidence = 0.0f;
        }
    }

    void fill(MotionFrame& out) const {
        const FaceTrack& ft = face.face();
        PartEstimate& f = out[PartId::Face];
        if (ft.active) {
            f.state = ft.state;
            f.x = ft.pos.x;
            f.y = ft.pos.y;
            f.radius = ft.r;
            f.z = zFromRadius(ft.r, ft.rCal > 0 ? ft.rCal : ft.r);
            f.confidence = ft.conf;
            f.rollDeg = ft.roll;
        }
        for (int h = 0; h < 2; ++h) {
            const HandTrack& t = hands.hands()[static_cast<std::size_t>(h)];
            PartEstimate& e = out[h == 0 ? PartId::RightHand : PartId::LeftHand];
            if (!t.active) continue;
            e.state = t.state;
            e.x = t.pos.x;
            e.y = t.pos.y;
            e.radius = t.r;
            e.z = zFromRadius(t.r, t.rCal > 0 ? t.rCal : t.r);
            e.confidence = t.conf;
            e.shape = t.shape.hysteresis().shape();
            out.chains[static_cast<std::size_t>(h)] = t.rings;
        }
    }
};

Tracker::Tracker(const TrackerSettings& settings) : impl_(new Impl(settings)) {}
Tracker::~Tracker() { delete impl_; }

MotionFrame Tracker::track(const cv::Mat& frame, std::int64_t frameIndex, double timeS) {
    return impl_->run(frame, frameIndex, timeS);
}

void Tracker::reset() {
    impl_->resetAll();
    impl_->frameSize = {};
    impl_->framesSeen = 0;
    impl_->clock.reset();
}

bool Tracker::seedFace(const cv::Mat& frame, cv::Rect faceRect) {
    const cv::Mat* img = impl_->prepare(frame);
    if (!img) return false;
    const int minSide = impl_->tuning.minSeedFaceSidePx;
    const cv::Rect r = faceRect & cv::Rect(0, 0, img->cols, img->rows);
    if (r.width < minSide || r.height < minSide) return false;
    const cv::Rect inner(r.x + r.width / 4, r.y + r.height / 4, std::max(1, r.width / 2), std::max(1, r.height / 2));
    if (!impl_->skin.learn(*img, inner)) return false;
    impl_->frameSize = img->size();
    impl_->face.start({static_cast<float>(r.x) + 0.5f * static_cast<float>(r.width),
                       static_cast<float>(r.y) + 0.5f * static_cast<float>(r.height)},
                      0.5f * std::sqrt(static_cast<float>(r.width * r.height)));
    return true;
}

bool Tracker::calibrateShape(PartId hand, HandShape shape) {
    if (hand == PartId::Face || shape == HandShape::Unknown) return false;
    HandPair& hands = impl_->hands.hands();
    HandTrack& t = hands[hand == PartId::RightHand ? 0 : 1];
    if (!t.active || !t.histValid) return false;
    for (HandTrack& u : hands) u.shape.setTemplate(shape, t.lastHist);
    return true;
}

const std::vector<ShapeEvent>& Tracker::shapeEvents() const { return impl_->events; }
const std::string& Tracker::faceDetectorMessage() const { return impl_->face.detectorMessage(); }
const std::string& Tracker::inputMessage() const { return impl_->inputMsg; }

}  // namespace hd
