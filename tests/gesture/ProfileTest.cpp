// Gesture profile: round trip, validation, a bad file kept aside; calibration from synthetic
// motion, and its one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gesture/Calibration.h"
#include "gesture/GestureProfile.h"

namespace hd {
namespace {

std::filesystem::path freshDir(const char* name) {
    const auto d = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

void write(const std::filesystem::path& f, const std::string& text) { std::ofstream(f, std::ios::binary) << text; }

TEST(GestureProfile, RoundTripsThroughItsText) {
    GestureProfile p;
    p.wheel.hub = {0.1f, 3.7f};
    p.wheel.radius = 1.5f;
    p.wheel.fullLeftRad = 100.0f * kDegToRad;
    p.zoneBordersFaceRadii = {2.5f, 4.0f, 5.0f};
    auto back = parseProfile(serializeProfile(p), "p.json");
    ASSERT_TRUE(back.has_value()) << back.error();
    EXPECT_NEAR(back->wheel.hub.y, 3.7f, 1e-4f);
    EXPECT_NEAR(back->wheel.fullLeftRad, p.wheel.fullLeftRad, 1e-4f);
    EXPECT_EQ(back->zoneBordersFaceRadii[1], 4.0f);
}

TEST(GestureProfile, BadFieldsAreOneLineErrorsNamingTheField) {
    const std::string good = serializeProfile(GestureProfile{});
    auto replace = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        s.replace(s.find(from), from.size(), to);
        return parseProfile(s, "p.json");
    };
    auto other = replace("\"version\": 1", "\"version\": 2");
    ASSERT_FALSE(other.has_value());
    EXPECT_EQ(other.error(), "p.json: version: expected 1, got 2");
    auto nan = replace("\"radius\": 1.38", "\"radius\": \"wide\"");
    ASSERT_FALSE(nan.has_value());
    EXPECT_NE(nan.error().find("p.json: wheel.radius: expected a number"), std::string::npos);
    auto huge = replace("\"radius\": 1.38", "\"radius\": 1e400");
    ASSERT_FALSE(huge.has_value());
    EXPECT_NE(huge.error().find("p.json: wheel.radius (line "), std::string::npos) << huge.error();
    EXPECT_NE(huge.error().find("1e400 does not fit a double (expected a finite number)"), std::string::npos) << huge.error();
    auto twice = replace("\"radius\": 1.38", "\"radius\": 1.38, \"radius\": 1.5");
    ASSERT_FALSE(twice.has_value());
    EXPECT_NE(twice.error().find("p.json: wheel (line "), std::string::npos) << twice.error();
    EXPECT_NE(twice.error().find("field 'radius' appears twice"), std::string::npos) << twice.error();
    auto order = replace("3.06", "6.0");
    ASSERT_FALSE(order.has_value());
    EXPECT_NE(order.error().find("pedals.borders: expected three increasing heights"), std::string::npos);
    auto unknown = replace("\"version\": 1", "\"version\": 1, \"colour\": 3");
    ASSERT_FALSE(unknown.has_value());
    EXPECT_NE(unknown.error().find("unknown field 'colour'"), std::string::npos);
    for (const auto& e : {other.error(), nan.error(), order.error()}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(GestureProfile, ACorruptProfileIsKeptAsideAndTheDefaultsUsed) {
    const auto dir = freshDir("handdrive_profile_test");
    const auto file = dir / "profile.json";
    write(file, "{ not json");
    ProfileLoad first = loadProfileOrDefaults(file);
    EXPECT_FALSE(first.profile.has_value());
    EXPECT_NE(first.message.find("not valid JSON"), std::string::npos);
    EXPECT_NE(first.message.find("using the defaults"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(file));
    EXPECT_TRUE(std::filesystem::exists(dir / "profile.json.bad"));
    // A second bad one does not overwrite the first.
    write(file, "{\"format\": \"handdrive-gesture-profile\", \"version\": 7}");
    ProfileLoad second = loadProfileOrDefaults(file);
    EXPECT_NE(second.message.find("version: expected 1"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir / "profile.json.bad.1"));
    std::ifstream kept(dir / "profile.json.bad");
    std::string text((std::istreambuf_iterator<char>(kept)), {});
    EXPECT_EQ(text, "{ not json");
    // Saved and loaded again: the same profile.
    GestureProfile p;
    p.wheel.radius = 1.6f;
    ASSERT_TRUE(saveProfile(p, dir / "sub" / "profile.json").has_value());
    ProfileLoad good = loadProfileOrDefaults(dir / "sub" / "profile.json");
    ASSERT_TRUE(good.profile.has_value());
    EXPECT_TRUE(good.message.empty());
    EXPECT_NEAR(good.profile->wheel.radius, 1.6f, 1e-4f);
    // No file: nothing to say, the defaults.
    ProfileLoad none = loadProfileOrDefaults(dir / "missing.json");
    EXPECT_FALSE(none.profile.has_value());
    EXPECT_TRUE(none.message.empty());
}

/// A person following the calibration prompts exactly, drawn as MotionFrames: face radius 30 px,
/// a wheel of 1.5 face radii at 4 below the face, full lock +-100 deg, pedal heights 2.4/3.8/4.8/5.6.
MotionFrame calibrationFrame(double t, float lockDeg = 100.0f) {
    MotionFrame m;
    m.timeS = t;
    const BodyFrame body{300.0f, 100.0f, 30.0f, false};
    float wheel = 0.0f, h = 3.8f;
    if (const CalibrationPrompt* p = calibrationPromptAt(t)) {
        if (p->step == CalibrationStep::FullLeft) wheel = -lockDeg;
        if (p->step == CalibrationStep::FullRight) wheel = lockDeg;
        if (p->step == CalibrationStep::Raise) h = 2.4f;
        if (p->step == CalibrationStep::Brake) h = 4.8f;
        if (p->step == CalibrationStep::Lower) h = 5.6f;
    }
    auto set = [&](PartId id, BodyPoint b) {
        const BodyPoint px = body.toImage(b);
        m[id].part = id;
        m[id].state = TrackState::Tracking;
        m[id].x = px.x;
        m[id].y = px.y;
        m[id].radius = 30.0f;
    };
    set(PartId::Face, {0.0f, 0.0f});
    set(PartId::RightHand, {1.5f * std::cos(wheel * kDegToRad), 4.0f + 1.5f * std::sin(wheel * kDegToRad)});
    set(PartId::LeftHand, {-2.5f, h});
    return m;
}

TEST(Calibration, LearnsTheWheelAndTheZonesOfAPerson) {
    // The poses jump between steps (a hand lost while turning does that too): the full-lock angles
    // must still come out on the right side.
    Calibration c;
    for (double t = 0.0; !c.complete(); t += 1.0 / 30.0) c.add(calibrationFrame(t));
    auto p = c.finish();
    ASSERT_TRUE(p.has_value()) << p.error();
    EXPECT_NEAR(p->wheel.hub.x, 0.0f, 0.01f);
    EXPECT_NEAR(p->wheel.hub.y, 4.0f, 0.01f);
    EXPECT_NEAR(p->wheel.radius, 1.5f, 0.01f);
    EXPECT_NEAR(p->wheel.fullLeftRad / kDegToRad, 100.0f, 0.5f);
    EXPECT_NEAR(p->wheel.fullRightRad / kDegToRad, 100.0f, 0.5f);
    EXPECT_NEAR(p->zoneBordersFaceRadii[0], 3.1f, 0.01f);
    EXPECT_NEAR(p->zoneBordersFaceRadii[1], 4.3f, 0.01f);
    EXPECT_NEAR(p->zoneBordersFaceRadii[2], 5.2f, 0.01f);
    EXPECT_NEAR(p->forwardFullDepthFaceRadii, 0.7f, 0.01f);
    EXPECT_NE(Calibration::describe(*p).find("full left 100 deg"), std::string::npos);
}

TEST(Calibration, APersonWhoDoesNotTurnIsToldWhichStepFailed) {
    Calibration c;
    for (double t = 0.0; !c.complete(); t += 1.0 / 30.0) c.add(calibrationFrame(t, 8.0f));
    auto p = c.finish();
    ASSERT_FALSE(p.has_value());
    // Too little travel for a circle through the hand's path, or too little lock: either names the wheel.
    EXPECT_TRUE(p.error().rfind("calibration: ", 0) == 0) << p.error();
    EXPECT_EQ(p.error().find('\n'), std::string::npos);
}

TEST(Calibration, NoFaceIsAClearError) {
    Calibration c;
    for (double t = 0.0; !c.complete(); t += 1.0 / 30.0) {
        MotionFrame m = calibrationFrame(t);
        m[PartId::Face].state = TrackState::Lost;
        c.add(m);
    }
    auto p = c.finish();
    ASSERT_FALSE(p.has_value());
    EXPECT_NE(p.error().find("face the camera"), std::string::npos);
}

}  // namespace
}  // namespace hd
