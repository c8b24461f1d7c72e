#include "common/JsonFile.h"

#include <gtest/gtest.h>

namespace hd {
namespace {

std::string errorOf(std::string_view text) {
    auto r = parseJson(text, "f.json");
    EXPECT_FALSE(r) << text;
    return r ? std::string() : r.error();
}

TEST(JsonFile, ParsesAWholeDocumentWithItsTypes) {
    auto r = parseJson(R"({"a": [1, -2, 3.5, true, null, "x"], "b": {"c": 18446744073709551615}})", "f.json");
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ((*r)["a"].size(), 6u);
    EXPECT_TRUE((*r)["a"][0].is_number_unsigned());
    EXPECT_TRUE((*r)["a"][1].is_number_integer());
    EXPECT_DOUBLE_EQ((*r)["a"][2].get<double>(), 3.5);
    EXPECT_EQ((*r)["a"][5], "x");
    EXPECT_EQ((*r)["b"]["c"].get<std::uint64_t>(), 18446744073709551615ull);
    EXPECT_TRUE(parseJson("3", "f.json"));
    EXPECT_TRUE(parseJson("\xEF\xBB\xBF[]", "f.json")) << "a UTF-8 byte-order mark is allowed";
}

TEST(JsonFile, OverflowNamesThePathLineAndColumn) {
    EXPECT_EQ(errorOf(R"([{"t":0,"steer":1e400}])"),
              "f.json: [0].steer (line 1, column 17): 1e400 does not fit a double (expected a finite number)");
    EXPECT_EQ(errorOf("{\n  \"a\": {\"b\": [1,\n  -2e999]}}"),
              "f.json: a.b[1] (line 3, column 3): -2e999 does not fit a double (expected a finite number)");
    EXPECT_EQ(errorOf("1e400"), "f.json: line 1, column 1: 1e400 does not fit a double (expected a finite number)");
}

TEST(JsonFile, ARepeatedKeyIsAnError) {
    EXPECT_EQ(errorOf(R"({"a": 1, "a": 2})"), "f.json: line 1, column 12: field 'a' appears twice (expected each field once)");
    EXPECT_EQ(errorOf(R"({"x": [{"k": 1}, {"k": 1, "k": 1}]})"),
              "f.json: x[1] (line 1, column 29): field 'k' appears twice (expected each field once)");
    EXPECT_TRUE(parseJson(R"([{"k": 1}, {"k": 1}])", "f.json")) << "the same key in two objects is fine";
}

TEST(JsonFile, SyntaxErrorsSayWhereAndWhat) {
    const std::string e = errorOf("{\n  \"a\": tru\n}");
    EXPECT_EQ(e.rfind("f.json: a (line 2, column 11): not valid JSON: syntax error while parsing value", 0), 0u) << e;
    EXPECT_EQ(errorOf("").rfind("f.json: line 1, column 1: not valid JSON: ", 0), 0u) << errorOf("");
    EXPECT_NE(errorOf("[1] 2").find("not valid JSON"), std::string::npos) << "trailing text is rejected";
    EXPECT_NE(errorOf("[NaN]").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("[Infinity]").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("[1] // comment").find("not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("\"\xff\"").find("not valid JSON"), std::string::npos) << "invalid UTF-8";
}

TEST(JsonFile, DeepNestingIsRefused) {
    const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
    EXPECT_TRUE(parseJson(ok, "f.json"));
    const std::string deep = std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
    const std::string e = errorOf(deep);
    EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
    EXPECT_NE(e.find("(line 1, column 65)"), std::string::npos) << e;
    // Far deeper than any stack would take recursively: refused at once, no crash.
    EXPECT_NE(errorOf(std::string(1000000, '[')).find("nested deeper"), std::string::npos);
}

TEST(JsonFile, EveryErrorIsOneLine) {
    for (const char* t : {"{\"a\\nb\": 1, \"a\\nb\": 2}", "[\n\n1,\n2e999]", "{\n\"a\"\n:\n}", "[\"\n\"]"}) {
        const std::string e = errorOf(t);
        EXPECT_FALSE(e.empty()) << t;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    EXPECT_NE(errorOf("{\"a\\nb\": 1, \"a\\nb\": 2}").find("field 'a\\x0ab' appears twice"), std::string::npos);
}

TEST(JsonFile, ReadJsonFileNamesAMissingFile) {
    auto r = readJsonFile("/no/such/file.json", "cannot open the test file");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "/no/such/file.json: cannot open the test file");
}

}  // namespace
}  // namespace hd
