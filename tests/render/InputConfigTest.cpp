#include "input/InputConfig.h"

#include <gtest/gtest.h>

namespace hd {
namespace {

const std::filesystem::path kSource = HANDDRIVE_SOURCE_DIR;

TEST(InputConfig, ShippedDefaultsMatchTheBuiltInOnes) {
    auto c = loadInputConfig(kSource / "assets/config/controls.json");
    ASSERT_TRUE(c) << c.error();
    const KeyboardSettings d;
    EXPECT_FLOAT_EQ(c->keyboard.steerRatePerS, d.steerRatePerS);
    EXPECT_NEAR(c->keyboard.highSpeedMps, d.highSpeedMps, 1e-4f);
    EXPECT_EQ(c->keys.left, KeyBindings{}.left);
    EXPECT_EQ(c->keys.quit, std::vector<std::string>{"ESCAPE"});
    EXPECT_FLOAT_EQ(c->gamepad.stickDeadZone, GamepadSettings{}.stickDeadZone);
}

TEST(InputConfig, PartialFileOverridesOnlyWhatItNames) {
    auto c = parseInputConfig(R"({"keyboard": {"steer_rate": 1.5, "keys": {"left": ["J"], "right": ["L"]}}})", "test");
    ASSERT_TRUE(c) << c.error();
    EXPECT_FLOAT_EQ(c->keyboard.steerRatePerS, 1.5f);
    EXPECT_FLOAT_EQ(c->keyboard.centreRatePerS, KeyboardSettings{}.centreRatePerS);
    EXPECT_EQ(c->keys.left, std::vector<std::string>{"J"});
    EXPECT_EQ(c->keys.throttle, KeyBindings{}.throttle);
}

TEST(InputConfig, BadFilesNameTheFieldInOneLine) {
    auto bad = [](const char* text) {
        auto c = parseInputConfig(text, "controls.json");
        EXPECT_FALSE(c) << text;
        return c ? std::string() : c.error();
    };
    EXPECT_NE(bad("{not json").find("controls.json: line 1, column 3: not valid JSON"), std::string::npos);
    EXPECT_NE(bad(R"({"keyboard": {"steer_rate": -1}})").find("keyboard.steer_rate"), std::string::npos);
    EXPECT_NE(bad(R"({"keyboard": {"steer_rate": "fast"}})").find("expected a number"), std::string::npos);
    EXPECT_NE(bad(R"({"keyboard": {"keys": {"left": ["NOPE"]}}})").find("unknown key \"NOPE\""), std::string::npos);
    EXPECT_NE(bad(R"({"keyboard": {"keys": {"left": []}}})").find("non-empty list"), std::string::npos);
    EXPECT_NE(bad(R"({"mouse": {}})").find("unknown field 'mouse'"), std::string::npos);
    EXPECT_NE(bad(R"({"gamepad": {"stick_dead_zone": 2}})").find("gamepad.stick_dead_zone"), std::string::npos);
    for (const char* t : {"{not json", R"({"mouse": {}})"}) EXPECT_EQ(bad(t).find('\n'), std::string::npos);
    auto missing = loadInputConfig("/nonexistent/controls.json");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().find("/nonexistent/controls.json"), std::string::npos);
}

TEST(InputConfig, HandButtonsAndGestures) {
    // The shipped file's gesture sections are the built-in defaults.
    auto shipped = loadInputConfig(kSource / "assets/config/controls.json");
    ASSERT_TRUE(shipped) << shipped.error();
    EXPECT_EQ(shipped->handButtons.leftFist, HandButtonBindings{}.leftFist);
    EXPECT_EQ(shipped->handButtons.rightFist, HandButtonBindings{}.rightFist);
    EXPECT_FLOAT_EQ(shipped->gestures.fullLockDeg, GestureConfig{}.fullLockDeg);
    EXPECT_FLOAT_EQ(shipped->gestures.zoneHysteresis, GestureConfig{}.zoneHysteresis);
    auto c = parseInputConfig(R"({"hand_buttons": {"right_open": "reset"}, "gestures": {"full_lock_deg": 90}})", "test");
    ASSERT_TRUE(c) << c.error();
    EXPECT_EQ(c->handButtons.rightOpen, GameAction::Reset);
    EXPECT_EQ(c->handButtons.leftFist, GameAction::Camera);
    EXPECT_FLOAT_EQ(c->gestures.fullLockDeg, 90.0f);
    auto bad = [](const char* text) {
        auto r = parseInputConfig(text, "controls.json");
        EXPECT_FALSE(r) << text;
        return r ? std::string() : r.error();
    };
    EXPECT_NE(bad(R"({"hand_buttons": {"left_fist": "jump"}})").find("controls.json: hand_buttons.left_fist: expected"), std::string::npos);
    EXPECT_NE(bad(R"({"hand_buttons": {"left_thumb": "camera"}})").find("unknown field 'left_thumb'"), std::string::npos);
    EXPECT_EQ(bad(R"({"gestures": {"full_lock_deg": 1e400}})"),
              "controls.json: gestures.full_lock_deg (line 1, column 32): 1e400 does not fit a double (expected a finite number)");
    EXPECT_NE(bad(R"({"gamepad": {"steer_exponent": 2, "steer_exponent": 3}})").find("controls.json: gamepad (line 1, column 50): field 'steer_exponent' appears twice"),
              std::string::npos);
    EXPECT_NE(bad(R"({"gestures": {"full_lock_deg": 5}})").find("controls.json: gestures.full_lock_deg: expected"), std::string::npos);
    EXPECT_NE(bad(R"({"gestures": {"dead_zone_deg": "small"}})").find("gestures.dead_zone_deg: expected a number"), std::string::npos);
}

TEST(InputConfig, KeyNames) {
    for (const char* k : {"A", "Z", "0", "F1", "F12", "SPACE", "LEFT_SHIFT", "ESCAPE"}) EXPECT_TRUE(isKnownKeyName(k)) << k;
    for (const char* k : {"a", "F13", "F0", "F01", "", "SPACEBAR"}) EXPECT_FALSE(isKnownKeyName(k)) << k;
}

}  // namespace
}  // namespace hd
