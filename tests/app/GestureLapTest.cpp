// End to end, no window and no camera: a synthetic person drives a full lap with their hands.
// controls (the autopilot, as the person's intention) -> synthetic driver video -> tracker ->
// gestures -> simulation. The car must finish the lap on track within 15 % of the autopilot's own
// lap time; the steer the gestures reconstruct and the zone they pick are compared with what the
// person meant, frame by frame, and both errors are reported and guarded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/DriveSession.h"
#include "app/GestureDrive.h"
#include "app/GestureSource.h"

#ifndef HANDDRIVE_SOURCE_DIR
#define HANDDRIVE_SOURCE_DIR "."
#endif

namespace hd {
namespace {

DriveOptions lapOptions() {
    DriveOptions o;
    o.dataDir = HANDDRIVE_SOURCE_DIR;
    o.laps = 1;
    o.durationS = 300.0;
    return o;
}

struct LapResult {
    double lapS = 0.0;
    bool finished = false;
    double offTrackS = 0.0;
    double steerRms = 0.0;
    double wrongZoneShare = 0.0;
    std::int64_t frames = 0;
};

LapResult gestureLap(int width, int height) {
    DriveOptions o = lapOptions();
    auto session = DriveSession::create(o);
    EXPECT_TRUE(session.has_value());
    DriveSession& s = **session;
    GestureDriveSettings ds;
    GestureSourceSettings gs;
    gs.demo.width = width;
    gs.demo.height = height;
    gs.demo.durationS = *o.durationS;
    gs.demo.gestures = ds.gestures;
    auto source = GestureSource::open(InputSpec{}, s.simulation(), gs);
    EXPECT_TRUE(source.has_value()) << source.error();
    const DemoDriver* person = (*source)->demo();
    GestureDrive hands(std::move(*source), ds);
    LapResult r;
    double sq = 0.0;
    std::int64_t wrong = 0, compared = 0, lastFrames = 0;
    while (!s.finished()) {
        const auto c = hands.controlsFor(s.simulation());
        if (!c) break;
        if (hands.framesTaken() != lastFrames) {
            // Frame by frame: what the gestures made of it against what the person meant.
            lastFrames = hands.framesTaken();
            const Controls& got = hands.gestures().controls();
            const float lock = KeyboardDriver(ds.gestures.speedLimit).lockAt(s.simulation().car().speedMps);
            const float meant = std::clamp(person->intended().steer, -lock, lock);
            sq += static_cast<double>((got.steer - meant) * (got.steer - meant));
            wrong += got.zone != person->intendedZone() ? 1 : 0;
            ++compared;
        }
        s.step(*c);
        if (!s.simulation().trackStatus().onTrack) r.offTrackS += s.simulation().dt();
    }
    r.frames = compared;
    r.steerRms = compared ? std::sqrt(sq / static_cast<double>(compared)) : 1.0;
    r.wrongZoneShare = compared ? static_cast<double>(wrong) / static_cast<double>(compared) : 1.0;
    const auto& laps = s.simulation().laps().lapTimes();
    r.finished = !laps.empty();
    if (r.finished) r.lapS = laps.front();
    return r;
}

TEST(GestureLap, SyntheticDriverFinishesALapWithTheirHands) {
    DriveOptions o = lapOptions();
    o.autopilot = true;
    auto pilot = DriveSession::create(o);
    ASSERT_TRUE(pilot.has_value()) << pilot.error();
    runHeadless(**pilot);
    ASSERT_FALSE((*pilot)->simulation().laps().lapTimes().empty());
    const double autopilotLapS = (*pilot)->simulation().laps().lapTimes().front();

    const LapResult r = gestureLap(320, 240);
    std::printf("[ lap ] autopilot %.2f s, gestures %.2f s (%+.1f %%), off track %.2f s, steer RMS error %.3f, wrong zone %.1f %% of %lld frames\n",
                autopilotLapS, r.lapS, 100.0 * (r.lapS / autopilotLapS - 1.0), r.offTrackS, r.steerRms,
                100.0 * r.wrongZoneShare, static_cast<long long>(r.frames));
    ASSERT_TRUE(r.finished);
    EXPECT_LE(std::fabs(r.lapS / autopilotLapS - 1.0), 0.15);
    EXPECT_LT(r.offTrackS, 0.5);
    EXPECT_LT(r.steerRms, 0.12);
    EXPECT_LT(r.wrongZoneShare, 0.10);
}

}  // namespace
}  // namespace hd
