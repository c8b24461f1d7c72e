// MotionRecording's text: round trips of every record, exact floats, and the damage rules (cut
// short, a bad field, NaN and infinity, out of range, ticks going back, counts that disagree, a
// wrong version or header). Pure functions over text, no files.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "app/MotionRecording.h"

namespace hd {
namespace {

MotionFrame sampleFrame(std::int64_t index, double timeS) {
    MotionFrame m;
    m.frameIndex = index;
    m.timeS = timeS;
    for (PartId id : kAllParts) {
        PartEstimate& p = m[id];
        p.part = id;
        p.state = id == PartId::Face ? TrackState::Occluded : TrackState::Tracking;
        p.x = 100.125f + static_cast<float>(index);
        p.y = 1.0f / 3.0f;
        p.radius = 24.817207f;
        p.z = 1.0001606f;
        p.confidence = 0.75f;
        p.shape = id == PartId::LeftHand ? HandShape::Fist : HandShape::Open;
        p.rollDeg = id == PartId::Face ? -12.5f : 0.0f;
    }
    return m;
}

Controls sampleControls(float steer) {
    Controls c;
    c.steer = steer;
    c.throttle = 0.1f;
    c.brake = 0.0f;
    c.zone = PedalZone::Forward;
    return c;
}

MotionRecordingHeader sampleHeader() {
    MotionRecordingHeader h;
    h.track = "default";
    h.car = "assets/cars/compact.json";
    h.pipelineDelayS = 0.04;
    h.input = "video, with a comma.avi";
    h.command = "drive";
    return h;
}

/// A small complete recording: two frames, three controls records and a reset.
std::string sampleText() {
    std::string t = formatRecordingHeader(sampleHeader());
    t += formatMotionRecord(0, sampleFrame(0, 0.0));
    t += formatControlsRecord(0, sampleControls(-1.0f / 3.0f));
    t += formatMotionRecord(8, sampleFrame(1, 1.0 / 30.0));
    t += formatControlsRecord(8, sampleControls(0.123456789f));
    t += formatResetRecord(12);
    t += formatControlsRecord(12, sampleControls(1.0f));
    t += formatEndRecord(20, 2, 3);
    return t;
}

MotionRecording parsed(const std::string& text) {
    std::string error;
    auto r = parseMotionRecording(text, "rec", &error);
    EXPECT_TRUE(r.has_value()) << error;
    return r ? *r : MotionRecording{};
}

std::string fatal(const std::string& text) {
    std::string error;
    auto r = parseMotionRecording(text, "rec", &error);
    EXPECT_FALSE(r.has_value());
    return error;
}

/// `text` with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto p = text.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return p == std::string::npos ? text : text.replace(p, from.size(), to);
}

TEST(MotionRecording, EveryRecordRoundTripsExactly) {
    const MotionRecording r = parsed(sampleText());
    EXPECT_TRUE(r.complete);
    EXPECT_TRUE(r.damage.empty());
    EXPECT_EQ(r.playableTicks, 20u);
    EXPECT_EQ(r.header.track, "default");
    EXPECT_EQ(r.header.car, "assets/cars/compact.json");
    EXPECT_EQ(r.header.input, "video, with a comma.avi");
    ASSERT_TRUE(r.header.pipelineDelayS.has_value());
    EXPECT_EQ(*r.header.pipelineDelayS, 0.04);
    EXPECT_EQ(r.header.tickRateHz, 240.0);
    ASSERT_EQ(r.controls.size(), 3u);
    EXPECT_EQ(r.controls[0].tick, 0u);
    EXPECT_EQ(r.controls[0].controls.steer, -1.0f / 3.0f);  // bit-exact, not approximately
    EXPECT_EQ(r.controls[1].controls.steer, 0.123456789f);
    EXPECT_EQ(r.controls[2].tick, 12u);
    EXPECT_EQ(r.controls[1].controls.zone, PedalZone::Forward);
    ASSERT_EQ(r.resets.size(), 1u);
    EXPECT_EQ(r.resets[0], 12u);
    ASSERT_EQ(r.motion.size(), 2u);
    EXPECT_EQ(r.motion[1].tick, 8u);
    EXPECT_EQ(r.motion[1].motion.timeS, 1.0 / 30.0);
    const MotionFrame want = sampleFrame(1, 1.0 / 30.0);
    for (PartId id : kAllParts) {
        const PartEstimate &a = r.motion[1].motion[id], &b = want[id];
        EXPECT_EQ(a.part, b.part);
        EXPECT_EQ(a.state, b.state);
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.radius, b.radius);
        EXPECT_EQ(a.z, b.z);
        EXPECT_EQ(a.confidence, b.confidence);
        EXPECT_EQ(a.shape, b.shape);
        EXPECT_EQ(a.rollDeg, b.rollDeg);
    }
    // Writing what was read gives the same text.
    std::string again = formatRecordingHeader(r.header);
    again += formatMotionRecord(r.motion[0].tick, r.motion[0].motion);
    EXPECT_EQ(sampleText().substr(0, again.size()), again);
}

TEST(MotionRecording, CarriageReturnsAndCommentsAreRead) {
    std::string crlf;
    for (char c : sampleText()) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    const std::string withComment = replaced(crlf, "motion,0,", "# a note\r\n\r\nmotion,0,");
    const MotionRecording r = parsed(withComment);
    EXPECT_TRUE(r.complete) << r.damage;
    EXPECT_EQ(r.controls.size(), 3u);
}

TEST(MotionRecording, ACutShortFilePlaysToItsLastWholeRecord) {
    const std::string text = sampleText();
    // Cut inside the reset line: the records before it play, up to tick 8's controls.
    const auto cutAt = text.find("reset,12") + 4;
    const MotionRecording r = parsed(text.substr(0, cutAt));
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.controls.size(), 2u);
    EXPECT_EQ(r.playableTicks, 9u);
    EXPECT_EQ(r.damageLine, 13);
    EXPECT_EQ(r.damage, "line 13: the line is cut short (no newline at its end)");
    EXPECT_EQ(damageMessage(r, "rec"), "rec: line 13: the line is cut short (no newline at its end) (stopped here, played 0.04 s)");
    // Cut right after a whole line: no end record.
    const auto lineEnd = text.find("end,");
    const MotionRecording e = parsed(text.substr(0, lineEnd));
    EXPECT_FALSE(e.complete);
    EXPECT_EQ(e.playableTicks, 13u);
    EXPECT_EQ(e.damage, "line 15: the file ends without its end record (cut short?)");
    // A motion record last: its tick's controls may have been lost, so that tick is not played.
    const auto secondControls = text.find("controls,8,");
    EXPECT_EQ(parsed(text.substr(0, secondControls)).playableTicks, 8u);
}

TEST(MotionRecording, BadFieldsAreDamageNamingTheLineAndField) {
    const std::string text = sampleText();
    struct Case {
        std::string from, to, damage;
    };
    const Case cases[] = {
        {"controls,8,0.12345679", "controls,8,nan", "line 12: field 'steer': expected a finite number in -1..1, got 'nan'"},
        {"controls,8,0.12345679", "controls,8,inf", "line 12: field 'steer': expected a finite number in -1..1, got 'inf'"},
        // A number that does not fit a double is refused like NaN, never read as infinity.
        {"controls,8,0.12345679", "controls,8,1e400", "line 12: field 'steer': expected a finite number in -1..1, got '1e400'"},
        {"motion,8,1,0.03333333333333333", "motion,8,1,1e400", "line 11: field 'time_s': expected a finite number of seconds 0..1e9, got '1e400'"},
        {"controls,8,", "controls,99999999999999999999999,", "line 12: field 'tick': expected a whole number 0..1099511627776, got '99999999999999999999999'"},
        {"controls,8,0.12345679", "controls,8,1.5", "line 12: field 'steer': expected a finite number in -1..1, got '1.5'"},
        {"controls,8,0.12345679,0.1", "controls,8,0.1,-0.1", "line 12: field 'throttle': expected a finite number in 0..1, got '-0.1'"},
        {"controls,8,0.12345679,0.1,0,0,forward", "controls,8,0.1,0.1,0,2,forward", "line 12: field 'reverse': expected 0 or 1, got '2'"},
        {"controls,8,0.12345679,0.1,0,0,forward", "controls,8,0.1,0.1,0,0,sideways",
         "line 12: field 'zone': expected none, forward, neutral, brake or reverse, got 'sideways'"},
        {"controls,8,", "controls,+8,", "line 12: field 'tick': expected a whole number 0..1099511627776, got '+8'"},
        {"controls,8,", "controls,-8,", "line 12: field 'tick': expected a whole number 0..1099511627776, got '-8'"},
        {"reset,12", "reset,3", "line 13: field 'tick': 3 goes back before tick 8"},
        {"reset,12", "reset", "line 13: reset: expected 2 fields (reset,tick), got 1"},
        {"reset,12", "banana,12", "line 13: unknown record 'banana' (expected motion, controls, reset or end)"},
        {"motion,8,1,0.03333333333333333", "motion,8,1,nan", "line 11: field 'time_s': expected a finite number of seconds 0..1e9, got 'nan'"},
        {",tracking,101.125", ",tracking,1e30", ""},
        {",occluded,", ",hidden,", "line 9: field 'face.state': expected tracking, occluded or lost, got 'hidden'"},
        {"end,20,2,3", "end,20,2,4", "line 15: end: the file holds 2 motion and 3 controls records, the end record says 2 and 4 (records lost?)"},
        {"end,20,2,3", "end,5,2,3", "line 15: field 'ticks': 5 is before the last record's tick"},
        {"end,20,2,3\n", "end,20,2,3\nreset,30\n", "line 16: nothing may follow the end record"},
        {"reset,12", "header,track,flat", "line 13: a header record after the first data record"},
    };
    for (const Case& c : cases) {
        const std::string bad = replaced(text, c.from, c.to);
        const MotionRecording r = parsed(bad);
        EXPECT_FALSE(r.damage.empty()) << c.to;
        if (!c.damage.empty()) {
            EXPECT_EQ(r.damage, c.damage) << c.to;
        }
        if (c.from.starts_with("end") && c.to.find("reset,30") != std::string::npos) {
            EXPECT_EQ(r.playableTicks, 20u);
        } else if (!c.from.starts_with("end")) {
            EXPECT_FALSE(r.complete) << c.to;
        }
        // Nothing that parsed can need sanitizing.
        for (const auto& rc : r.controls) EXPECT_TRUE(isValid(rc.controls));
    }
}

TEST(MotionRecording, AWrongVersionOrHeaderPlaysNothing) {
    const std::string text = sampleText();
    EXPECT_EQ(fatal(""), "rec: line 1: empty file, expected 'handdrive-motion-recording,1'");
    EXPECT_EQ(fatal(replaced(text, "recording,1", "recording,2")),
              "rec: line 1: format version '2' is not supported (this build reads version 1)");
    EXPECT_EQ(fatal("t,x,y,z\n1,2,3,4\n"), "rec: line 1: expected 'handdrive-motion-recording,1' (not a motion recording)");
    EXPECT_EQ(fatal(replaced(text, "header,tick_hz,240", "header,tick_hz,nan")), "rec: line 4: header 'tick_hz': expected a number 60..1000, got 'nan'");
    EXPECT_EQ(fatal(replaced(text, "header,tick_hz,240", "header,tick_hz,10")), "rec: line 4: header 'tick_hz': expected a number 60..1000, got '10'");
    EXPECT_EQ(fatal(replaced(text, "header,tick_hz,240\n", "")), "rec: line 8: the header lacks track, tick_hz or mode");
    EXPECT_EQ(fatal(replaced(text, "header,car,", "header,colour,")).substr(0, 32), "rec: line 3: unknown header 'col");
    EXPECT_EQ(fatal(replaced(text, "header,command,drive", "header,track,again")), "rec: line 8: header 'track' given twice");
    EXPECT_EQ(fatal(text.substr(0, text.find("header,mode"))), "rec: line 7: the file ends inside the header (expected records)");
}

TEST(MotionRecording, MutatedFilesNeverCrashAndNeverYieldInvalidControls) {
    // A small stand-in for the fuzzer (tests/fuzz/motion_recording): every byte flipped in turn.
    const std::string text = sampleText();
    std::uint32_t x = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        std::string bad = text;
        bad[i] = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
        std::string error;
        const auto r = parseMotionRecording(bad, "rec", &error);
        if (!r) {
            EXPECT_FALSE(error.empty());
            EXPECT_EQ(error.find('\n'), std::string::npos);
            continue;
        }
        for (const auto& rc : r->controls) EXPECT_TRUE(isValid(rc.controls)) << i;
        for (std::size_t k = 1; k < r->controls.size(); ++k) EXPECT_LE(r->controls[k - 1].tick, r->controls[k].tick);
        EXPECT_EQ(r->damage.find('\n'), std::string::npos);
    }
}

}  // namespace
}  // namespace hd
