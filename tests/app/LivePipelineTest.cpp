// The live pipeline's threads (capture -> tracking + gestures -> 240 Hz simulation) driven from a
// short synthetic video in real time. These tests run on the wall clock but assert behaviour only:
// every wait has a generous bound ("within 10 s") and no test measures how fast anything is (the
// latency figures live in tools/bench/GestureLatency.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <opencv2/videoio.hpp>
#include <unistd.h>

#include "app/DriveSession.h"
#include "app/GestureSource.h"
#include "app/LatestValue.h"
#include "app/LivePipeline.h"
#include "input/KeyboardDriver.h"
#include "synth/SyntheticDriver.h"

#ifndef HANDDRIVE_SOURCE_DIR
#define HANDDRIVE_SOURCE_DIR "."
#endif

namespace hd {
namespace {

using namespace std::chrono_literals;

/// A synthetic `drive` clip written as MJPG, one file per test process (CTest runs tests in parallel).
std::filesystem::path writeDriveVideo(const std::string& name, double seconds, int width = 320, int height = 240) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("handdrive_live_" + name + "_" + std::to_string(::getpid()) + ".avi");
    synth::SynthConfig cfg;
    cfg.scenario = "drive";
    cfg.width = width;
    cfg.height = height;
    cfg.fps = 30.0;
    cfg.frames = static_cast<std::int64_t>(std::lround(seconds * cfg.fps));
    synth::SyntheticDriver driver(cfg);
    EXPECT_TRUE(driver.ok()) << driver.error();
    cv::VideoWriter out(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), cfg.fps, cv::Size(width, height));
    EXPECT_TRUE(out.isOpened()) << path;
    cv::Mat frame;
    MotionFrame truth;
    while (driver.next(frame, truth)) out.write(frame);
    return path;
}

bool finite(const CarState& c) {
    return std::isfinite(c.speedMps) && std::isfinite(c.position.x) && std::isfinite(c.position.y) &&
           std::isfinite(c.position.z);
}

bool finite(const SimSnapshot& s) {
    return finite(s.previous) && finite(s.current) && std::isfinite(s.applied.steer) && std::isfinite(s.applied.throttle) &&
           std::isfinite(s.applied.brake) && std::isfinite(s.lapTimeS) && std::isfinite(s.dtS);
}

/// A drive session on the default circuit, a pipeline over the video, and a poller that checks
/// every snapshot it sees for NaN.
class LivePipelineTest : public ::testing::Test {
protected:
    void open(const std::filesystem::path& video) {
        video_ = video;
        DriveOptions o;
        o.dataDir = HANDDRIVE_SOURCE_DIR;
        o.durationS = 3600.0;
        auto session = DriveSession::create(o);
        ASSERT_TRUE(session.has_value()) << session.error();
        session_ = std::move(*session);
        InputSpec spec;
        spec.kind = InputSpec::Kind::File;
        spec.path = video.string();
        auto source = GestureSource::open(spec, session_->simulation(), GestureSourceSettings{});
        ASSERT_TRUE(source.has_value()) << source.error();
        pipeline_ = std::make_unique<LivePipeline>(std::move(*source), session_->simulation(), LivePipelineSettings{},
                                                   [this](const Controls& c) { session_->step(c); });
    }
    void TearDown() override {
        pipeline_.reset();
        if (!video_.empty()) std::filesystem::remove(video_);
    }

    /// Polls snapshots every few ms until `done` holds or `limit` passes; checks each for NaN and
    /// takes the hand-button events as the window would. True when `done` held.
    bool waitFor(const std::function<bool(const SimSnapshot&)>& done, std::chrono::milliseconds limit = 10s) {
        const auto end = std::chrono::steady_clock::now() + limit;
        while (std::chrono::steady_clock::now() < end) {
            const auto s = pipeline_->snapshot();
            EXPECT_TRUE(s.has_value());
            if (s) {
                ++snapshotsSeen_;
                if (!finite(*s)) ++nanSnapshots_;
                last_ = *s;
                if (done(*s)) return true;
            }
            (void)pipeline_->takeEvents();
            std::this_thread::sleep_for(5ms);
        }
        return false;
    }

    std::filesystem::path video_;
    std::unique_ptr<DriveSession> session_;
    std::unique_ptr<LivePipeline> pipeline_;
    SimSnapshot last_;
    int snapshotsSeen_ = 0, nanSnapshots_ = 0;
};

TEST(LatestValue, NewerReturnsEachValueOnceWithItsSerial) {
    LatestValue<int> v;
    std::uint64_t seen = 0;
    EXPECT_FALSE(v.newer(seen).has_value());
    v.publish(1);
    v.publish(2);
    EXPECT_EQ(v.newer(seen), 2);
    EXPECT_EQ(seen, 2u);
    EXPECT_FALSE(v.newer(seen).has_value());
    v.publish(3);
    EXPECT_EQ(v.newer(seen), 3);
}

TEST_F(LivePipelineTest, DestroyingWithoutStartIsFine) {
    open(writeDriveVideo("nostart", 0.5));
    pipeline_->stop();  // stop() before start() is harmless too
    EXPECT_TRUE(pipeline_->inputMessage().empty());
    EXPECT_EQ(pipeline_->latency().framesCaptured, 0);
    pipeline_.reset();
}

TEST_F(LivePipelineTest, DrivesFromAVideoAndStopsCleanly) {
    open(writeDriveVideo("drive", 3.0));
    pipeline_->start();
    pipeline_->start();  // a second start() does nothing
    // The gestures read frames and their controls reach the car.
    ASSERT_TRUE(waitFor([&](const SimSnapshot&) {
        const auto g = pipeline_->latestGesture();
        return pipeline_->latency().framesTracked > 0 && g && g->fromFrame && g->controls.zone != PedalZone::None;
    })) << "no tracked frame with a pedal zone within 10 s";
    ASSERT_TRUE(waitFor([](const SimSnapshot& s) { return s.applied.zone != PedalZone::None && !s.manual; }));
    // Ticks go on: a later snapshot than the first one.
    const auto firstTick = pipeline_->snapshot()->tickedAt;
    ASSERT_TRUE(waitFor([&](const SimSnapshot& s) { return s.tickedAt > firstTick; }));
    EXPECT_GT(pipeline_->gestureSerial(), 0u);
    // One reading of both counters: frames go on flowing between two calls.
    const LiveLatency counted = pipeline_->latency();
    EXPECT_GT(counted.framesCaptured, 0);
    EXPECT_LE(counted.framesTracked, counted.framesCaptured);
    waitFor([](const SimSnapshot&) { return false; }, 500ms);  // a little more driving, checked for NaN
    pipeline_->stop();
    pipeline_->stop();  // twice is fine
    EXPECT_GT(snapshotsSeen_, 0);
    EXPECT_EQ(nanSnapshots_, 0);
    // Stopped: the simulation no longer ticks.
    const auto a = pipeline_->snapshot()->tickedAt;
    std::this_thread::sleep_for(50ms);
    EXPECT_EQ(pipeline_->snapshot()->tickedAt, a);
    (void)pipeline_->takeEvents();
}

TEST_F(LivePipelineTest, AWebcamThatDisappearsBrakesAndTheKeyboardTakesOver) {
    // The video's end stands for the webcam going away mid-drive.
    open(writeDriveVideo("gone", 2.0));
    pipeline_->start();
    ASSERT_TRUE(waitFor([&](const SimSnapshot&) { return !pipeline_->inputMessage().empty(); }))
        << "the end of the source was not reported within 10 s";
    const std::string message = pipeline_->inputMessage();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(video_.filename().string()), std::string::npos) << "does not name the source: " << message;

    // The gestures see nothing from now on: their failsafe brakes (Neutral at once, Brake after 0.5 s).
    ASSERT_TRUE(waitFor([](const SimSnapshot& s) { return s.applied.zone == PedalZone::Brake; }))
        << "the failsafe did not brake within 10 s; applied zone " << toString(last_.applied.zone);
    const float brakingFrom = last_.current.speedMps;
    float fastest = brakingFrom;
    waitFor([&](const SimSnapshot& s) {
        EXPECT_EQ(s.applied.zone, PedalZone::Brake);
        fastest = std::max(fastest, std::fabs(s.current.speedMps));
        return false;
    }, 1s);
    EXPECT_LE(fastest, std::fabs(brakingFrom) + 0.05f) << "the car sped up while the failsafe braked";
    EXPECT_EQ(pipeline_->inputMessage(), message);

    // The keyboard takes over: throttle held, as the window's KeyboardDriver gives it.
    KeyboardDriver keyboard;
    DriveKeys keys;
    keys.throttle = true;
    const Controls manual = keyboard.update(keys, 1.0f / 60.0f, last_.current.speedMps);
    ASSERT_GT(manual.throttle, 0.5f);
    pipeline_->setManualControls(manual);
    ASSERT_TRUE(waitFor([&](const SimSnapshot& s) {
        return s.manual && s.applied.zone == PedalZone::None && s.applied.throttle == manual.throttle;
    })) << "the manual controls were not applied within 10 s";
    const float manualFrom = last_.current.speedMps;
    EXPECT_TRUE(waitFor([&](const SimSnapshot& s) { return s.current.speedMps > manualFrom + 1.0f; }))
        << "the car did not speed up under the keyboard's throttle within 10 s (from " << manualFrom << " m/s)";

    // Handing back to the gestures: they still brake.
    pipeline_->setManualControls(std::nullopt);
    EXPECT_TRUE(waitFor([](const SimSnapshot& s) { return !s.manual && s.applied.zone == PedalZone::Brake; }));
    pipeline_->stop();
    EXPECT_EQ(nanSnapshots_, 0);
}

}  // namespace
}  // namespace hd
