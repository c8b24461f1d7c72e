// End to end, no window and no camera: a synthetic person drives a full lap with their hands.
// controls (the autopilot, as the person's intention) -> synthetic driver video -> tracker ->
// gestures -> simulation. The car must finish the lap on track within 15 % of the autopilot's own
// lap time; the steer the gestures reconstruct and the zone they pick are compared with what the
// person meant, frame by frame, and both errors are reported and guarded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/CalibrateCommand.h"
#include "app/DriveSession.h"
#include "app/GestureDrive.h"
#include "app/GestureSource.h"
#include "gesture/GestureProfile.h"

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

LapResult gestureLap(int width, int height, const std::optional<GestureProfile>& profile = {}) {
    DriveOptions o = lapOptions();
    auto session = DriveSession::create(o);
    EXPECT_TRUE(session.has_value());
    DriveSession& s = **session;
    GestureDriveSettings ds;
    if (profile) ds.gestures = profile->applyTo(ds.gestures);
    GestureSourceSettings gs;
    gs.demo.width = width;
    gs.demo.height = height;
    gs.demo.durationS = *o.durationS;
    gs.demo.gestures = GestureSettings{};  // the person drives the way they always do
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

/// Telemetry of a 12 s demo drive, every tick, as the file's bytes.
std::string demoTelemetry(const std::filesystem::path& file) {
    DriveOptions o = lapOptions();
    o.laps.reset();
    o.durationS = 12.0;
    o.telemetry = file;
    auto session = DriveSession::create(o);
    EXPECT_TRUE(session.has_value());
    GestureDriveSettings ds;
    GestureSourceSettings gs;
    gs.demo.width = 320;
    gs.demo.height = 240;
    gs.demo.durationS = 12.0;
    auto source = GestureSource::open(InputSpec{}, (*session)->simulation(), gs);
    EXPECT_TRUE(source.has_value());
    GestureDrive hands(std::move(*source), ds);
    while (!(*session)->finished())
        if (auto c = hands.controlsFor((*session)->simulation())) (*session)->step(*c);
    session->reset();  // closes the telemetry file
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(GestureLap, TheSameDemoGivesByteIdenticalTelemetry) {
    const auto dir = std::filesystem::temp_directory_path() / "handdrive_lap_test";
    std::filesystem::create_directories(dir);
    const std::string a = demoTelemetry(dir / "a.csv");
    const std::string b = demoTelemetry(dir / "b.csv");
    ASSERT_GT(a.size(), 10000u);
    EXPECT_TRUE(a == b) << "two runs of the same demo drive differ";
    // And the gestures drove: the forward zone was picked, and the car covered ground.
    EXPECT_NE(a.find(",forward,"), std::string::npos);
    const auto lastLine = a.substr(a.rfind('\n', a.size() - 2) + 1);
    std::stringstream row(lastLine);
    std::string t, x, y, z;
    std::getline(row, t, ','), std::getline(row, x, ','), std::getline(row, y, ','), std::getline(row, z, ',');
    EXPECT_GT(std::hypot(std::stod(x), std::stod(z)), 50.0) << lastLine;
}

TEST(GestureLap, CalibratedDriverFinishesALap) {
    // The product's first-start flow: the person performs the guided calibration, the profile is
    // stored and read back, and the lap is driven with it.
    const auto dir = std::filesystem::temp_directory_path() / "handdrive_lap_test";
    std::filesystem::create_directories(dir);
    CalibrateOptions c;
    c.dataDir = HANDDRIVE_SOURCE_DIR;
    c.profile = dir / "profile.json";
    auto said = runCalibration(c);
    ASSERT_TRUE(said.has_value()) << said.error();
    std::printf("%s", said->c_str());
    const ProfileLoad p = loadProfileOrDefaults(c.profile);
    ASSERT_TRUE(p.profile.has_value()) << p.message;
    // What it learned is near the person's real geometry, which the defaults were measured from.
    const GestureProfile defaults;
    EXPECT_NEAR(p.profile->wheel.hub.y, defaults.wheel.hub.y, 0.3f);
    EXPECT_NEAR(p.profile->wheel.radius, defaults.wheel.radius, 0.2f);
    EXPECT_NEAR(p.profile->wheel.fullLeftRad / kDegToRad, 120.0f, 10.0f);
    EXPECT_NEAR(p.profile->wheel.fullRightRad / kDegToRad, 120.0f, 10.0f);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(p.profile->zoneBordersFaceRadii[i], defaults.zoneBordersFaceRadii[i], 0.3f);

    const LapResult r = gestureLap(320, 240, p.profile);
    std::printf("[ lap, calibrated ] gestures %.2f s, off track %.2f s, steer RMS error %.3f, wrong zone %.1f %%\n", r.lapS, r.offTrackS,
                r.steerRms, 100.0 * r.wrongZoneShare);
    ASSERT_TRUE(r.finished);
    EXPECT_LT(r.offTrackS, 0.5);
    EXPECT_LT(r.steerRms, 0.12);
    EXPECT_LT(r.wrongZoneShare, 0.10);
}

}  // namespace
}  // namespace hd
