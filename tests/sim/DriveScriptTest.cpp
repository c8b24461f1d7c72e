#include "sim/DriveScript.h"

#include <gtest/gtest.h>

#include "SimTestUtil.h"

namespace hd {
namespace {

std::string parseError(std::string_view text) {
    auto s = DriveScript::parse(text, "drive.json");
    EXPECT_FALSE(s.has_value());
    return s ? std::string() : s.error();
}

bool contains(const std::string& s, std::string_view what) { return s.find(what) != std::string::npos; }

TEST(DriveScript, ParsesTheDocumentedExampleAndCarriesFieldsOver) {
    auto s = DriveScript::parse(R"([{"t":0,"zone":"forward","steer":0},{"t":12,"zone":"brake"},
                                    {"t":13,"zone":"none","throttle":0.5,"reverse":true,"steer":-0.25},
                                    {"t":14.5,"brake":1}])",
                                "x.json");
    ASSERT_TRUE(s) << s.error();
    ASSERT_EQ(s->entries().size(), 4u);
    EXPECT_EQ(s->at(0.0).zone, PedalZone::Forward);
    EXPECT_EQ(s->at(11.999).zone, PedalZone::Forward);
    EXPECT_EQ(s->at(12.0).zone, PedalZone::Brake);
    const Controls c = s->at(14.0);
    EXPECT_EQ(c.zone, PedalZone::None);
    EXPECT_FLOAT_EQ(c.throttle, 0.5f);
    EXPECT_TRUE(c.reverse);
    EXPECT_FLOAT_EQ(c.steer, -0.25f);
    const Controls d = s->at(100.0);  // brake added, the rest carried over
    EXPECT_FLOAT_EQ(d.brake, 1.0f);
    EXPECT_FLOAT_EQ(d.throttle, 0.5f);
    EXPECT_DOUBLE_EQ(s->lastEntryTime(), 14.5);
}

TEST(DriveScript, DefaultControlsBeforeTheFirstEntry) {
    auto s = DriveScript::parse(R"([{"t":2,"zone":"forward"}])", "x.json");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at(1.0), Controls{});
    EXPECT_EQ(s->at(2.0).zone, PedalZone::Forward);
}

TEST(DriveScript, MissingFileNamesTheFile) {
    auto s = DriveScript::load("/no/such/dir/drive.json");
    ASSERT_FALSE(s);
    EXPECT_TRUE(contains(s.error(), "/no/such/dir/drive.json: cannot open")) << s.error();
}

TEST(DriveScript, MalformedJsonSaysWhere) {
    const std::string e = parseError(R"([{"t":0, "zone": "forward"},)");
    EXPECT_TRUE(contains(e, "drive.json: [1] (line 1, column 29): not valid JSON: syntax error")) << e;
    EXPECT_TRUE(contains(e, "line")) << e;
}

// Issue 11: a number that does not fit a double used to abort the program (nlohmann's out_of_range.406
// escaped, exit 134). Now it is one line naming the file, the entry and the field.
TEST(DriveScript, ANumberThatDoesNotFitADoubleIsOneLine) {
    const std::string steer = parseError(R"([{"t":0,"steer":1e400}])");
    EXPECT_EQ(steer, "drive.json: [0].steer (line 1, column 17): 1e400 does not fit a double (expected a finite number)");
    const std::string t = parseError(R"([{"t":0},{"t":1e400,"zone":"forward"}])");
    EXPECT_TRUE(contains(t, "drive.json: [1].t (line 1, column 15): 1e400 does not fit a double")) << t;
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"throttle":-1e999}])"), "[0].throttle")) ;
}

TEST(DriveScript, AFieldGivenTwiceIsAnError) {
    const std::string e = parseError(R"([{"t":0,"steer":0.5,"steer":-0.5}])");
    EXPECT_TRUE(contains(e, "drive.json: [0] (line 1, column 27): field 'steer' appears twice (expected each field once)")) << e;
}

TEST(DriveScript, AKeyWithANewlineStaysOneLine) {
    const std::string e = parseError(R"([{"t":0,"a\nb":1}])");
    EXPECT_TRUE(contains(e, "unknown field 'a\\x0ab'")) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(DriveScript, UnknownFieldNamesEntryAndField) {
    const std::string e = parseError(R"([{"t":0},{"t":1,"stear":0.5}])");
    EXPECT_TRUE(contains(e, "drive.json: entry 1: unknown field 'stear'")) << e;
    EXPECT_TRUE(contains(e, "expected t, zone, steer, throttle, brake, reverse")) << e;
}

TEST(DriveScript, OutOfRangeValuesAreRejected) {
    auto file = DriveScript::load(test::dataDir() / "tests/sim/data/bad_range.json");
    ASSERT_FALSE(file);
    EXPECT_TRUE(contains(file.error(), "bad_range.json: entry 1: field 'steer': expected -1..1")) << file.error();
    EXPECT_TRUE(contains(file.error(), "got 1.5")) << file.error();
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"throttle":-0.1}])"), "entry 0: field 'throttle': expected 0..1"));
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"brake":2}])"), "entry 0: field 'brake': expected 0..1"));
    EXPECT_TRUE(contains(parseError(R"([{"t":-1}])"), "entry 0: field 't': expected 0..1e+06"));
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"zone":"sideways"}])"), "entry 0: field 'zone': expected one of"));
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"reverse":1}])"), "entry 0: field 'reverse': expected true or false"));
    EXPECT_TRUE(contains(parseError(R"([{"t":0,"steer":"left"}])"), "entry 0: field 'steer': expected a number"));
}

TEST(DriveScript, TimesMustIncrease) {
    const std::string e = parseError(R"([{"t":0},{"t":5},{"t":5}])");
    EXPECT_TRUE(contains(e, "drive.json: entry 2: field 't': expected a time after the previous entry's 5 s, got 5")) << e;
    EXPECT_TRUE(contains(parseError(R"([{"t":3},{"t":1}])"), "entry 1: field 't'"));
}

TEST(DriveScript, ShapeErrors) {
    EXPECT_TRUE(contains(parseError(R"({"t":0})"), "drive.json: expected a JSON array"));
    EXPECT_TRUE(contains(parseError("[]"), "expected at least one entry"));
    EXPECT_TRUE(contains(parseError("[3]"), "entry 0: expected an object"));
    EXPECT_TRUE(contains(parseError(R"([{"zone":"forward"}])"), "entry 0: missing field 't'"));
}

}  // namespace
}  // namespace hd
