#include "drivesweep/io/json_document.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "support/problems.hpp"

namespace drivesweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// gmock is not linked; a small substring predicate with a readable failure.
::testing::AssertionResult Contains(const std::string& text, std::string_view part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << '"' << text << "\" does not contain \"" << part << '"';
}

// The problems thrown by parse_json_text(text, "s.json") and read_json_file(path); a test
// failure when nothing is thrown.
std::vector<std::string> problems_of_text(std::string_view text) {
  return test::problems_of([&] { (void)parse_json_text(text, "s.json"); }, text);
}
std::vector<std::string> problems_of_file(const fs::path& path) {
  return test::problems_of([&] { (void)read_json_file(path); }, path.string());
}

// A uniquely named temporary file (or directory), removed when the test ends.
class TempPath {
 public:
  TempPath() {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("drivesweep_" + std::string(info->name()) + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++) + ".json");
  }
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  ~TempPath() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }
  void write(std::string_view contents) const {
    std::ofstream out(path_, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  }

 private:
  fs::path path_;
};

TEST(JsonDocument, ValidDocumentParsesIntoObject) {
  const auto doc =
      parse_json_text(R"({"name": "x", "parameters": {"gearbox_reduction": [19, 20.5], "ok": true,)"
                      R"( "none": null}, "arr": [{"a": 1}, {"a": 2}]})",
                      "studies/kestrel.json");
  EXPECT_EQ(doc.path, "studies/kestrel.json");
  ASSERT_TRUE(doc.root.is_object());
  EXPECT_EQ(doc.root["name"], "x");
  EXPECT_EQ(doc.root["parameters"]["gearbox_reduction"][1].get<double>(), 20.5);
  EXPECT_TRUE(doc.root["parameters"]["none"].is_null());
  EXPECT_EQ(doc.root["arr"][1]["a"], 2);
  EXPECT_EQ(doc.root.size(), 3U);
}

TEST(JsonDocument, SameKeyInDifferentObjectsIsNotADuplicate) {
  const auto doc =
      parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})", "s.json");
  EXPECT_EQ(doc.root["c"][1]["x"], 4);
}

TEST(JsonDocument, ByteOrderMarkIsAccepted) {
  const auto doc = parse_json_text("\xEF\xBB\xBF{\"a\": 1}", "s.json");
  EXPECT_EQ(doc.root["a"], 1);
}

TEST(JsonDocument, ReadsValidFileAndKeepsPathAsGiven) {
  const TempPath file;
  file.write("{\n  \"total_weight_lb\": 30\n}\n");
  const auto doc = read_json_file(file.path());
  EXPECT_EQ(doc.path, file.path().string());
  EXPECT_EQ(doc.root["total_weight_lb"], 30);
}

TEST(JsonDocument, MissingFileIsReported) {
  const TempPath file;  // never written
  const auto problems = problems_of_file(file.path());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], file.path().string() + ": cannot open: no such file");
}

TEST(JsonDocument, DirectoryIsReported) {
  const TempPath dir;
  fs::create_directory(dir.path());
  const auto problems = problems_of_file(dir.path());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], dir.path().string() + ": is a directory, not a file");
}

TEST(JsonDocument, FileWithoutReadPermissionIsReported) {
  const TempPath file;
  file.write("{}");
  fs::permissions(file.path(), fs::perms::none);
  if (std::FILE* f = std::fopen(file.path().c_str(), "rb")) {  // e.g. running as root
    std::fclose(f);
    GTEST_SKIP() << "permissions are not enforced for this user";
  }
  const auto problems = problems_of_file(file.path());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], file.path().string() + ": cannot open: permission denied");
}

TEST(JsonDocument, ReadErrorIsReported) {
  // Opens fine but every read fails (EIO): address 0 is not mapped.
  const fs::path mem = "/proc/self/mem";
  if (!fs::exists(mem)) GTEST_SKIP() << "needs Linux /proc";
  const auto problems = problems_of_file(mem);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "/proc/self/mem: cannot read: "));
}

TEST(JsonDocument, EmptyFileIsReported) {
  const TempPath file;
  file.write("");
  const auto problems = problems_of_file(file.path());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], file.path().string() + ": file is empty; expected a JSON object");
}

TEST(JsonDocument, WhitespaceOnlyTextIsEmpty) {
  for (const std::string_view text : {" \n\t\r\n ", "\xEF\xBB\xBF\n"}) {
    const auto problems = problems_of_text(text);
    ASSERT_EQ(problems.size(), 1U);
    EXPECT_EQ(problems[0], "s.json: file is empty; expected a JSON object");
  }
}

TEST(JsonDocument, InvalidUtf8IsReportedWithLineAndColumn) {
  const auto problems = problems_of_text("{\n  \"a\": \"x\xFF\"}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:2:10: not valid UTF-8");
}

TEST(JsonDocument, OverlongSurrogateAndTruncatedUtf8AreRejected) {
  EXPECT_EQ(problems_of_text("{\"a\": \"\xC0\xAF\"}").at(0), "s.json:1:8: not valid UTF-8");
  EXPECT_EQ(problems_of_text("{\"a\": \"\xED\xA0\x80\"}").at(0), "s.json:1:8: not valid UTF-8");
  EXPECT_EQ(problems_of_text("{\"a\": \"\xE2\x82").at(0), "s.json:1:8: not valid UTF-8");
  EXPECT_EQ(problems_of_text("{\"a\": \"\xF4\x90\x80\x80\"}").at(0), "s.json:1:8: not valid UTF-8");
}

TEST(JsonDocument, SyntaxErrorNamesLineColumnAndReason) {
  const auto problems = problems_of_text("{\n  \"a\": 1,\n}\n");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:3:1: invalid JSON: unexpected '}'; expected string literal");
}

TEST(JsonDocument, ColumnCountsCharactersNotBytes) {
  // "é" is two bytes; the bad literal's last character read is the 11th character.
  const auto problems = problems_of_text("{\"\xC3\xA9\": tru}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:1:10: invalid JSON: invalid literal");
}

TEST(JsonDocument, UnexpectedTokenPointsAtItsStart) {
  const auto problems = problems_of_text("{\"a\" \"b\"}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "s.json:1:6: invalid JSON: unexpected string literal"));
}

TEST(JsonDocument, TruncatedJsonIsReportedAtEnd) {
  const auto problems = problems_of_text("{\"a\": [1, 2");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:1:12: invalid JSON: unexpected end of input; expected ']'");
}

TEST(JsonDocument, UnterminatedStringIsReported) {
  const auto problems = problems_of_text("{\"a\": \"abc");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "s.json:1:11: invalid JSON: invalid string: missing closing"));
}

TEST(JsonDocument, RawControlCharacterReasonOmitsLastRead) {
  const auto problems = problems_of_text("{\"a\": \"x\ny\"}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "s.json:1:9: invalid JSON: invalid string: control character"));
  EXPECT_FALSE(Contains(problems[0], "last read"));
}

TEST(JsonDocument, TrailingContentIsAnError) {
  const auto problems = problems_of_text("{}\n{}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:2:1: invalid JSON: unexpected '{'; expected end of input");
}

TEST(JsonDocument, SyntaxErrorIsReportedAloneEvenAfterDuplicates) {
  const auto problems = problems_of_text(R"({"a": 1, "a": 2, "b": })");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "invalid JSON"));
}

TEST(JsonDocument, OverflowingNumberIsAnErrorNotInfinity) {
  const auto problems = problems_of_text("{\"x\": [1,\n   -1e400]}");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0], "s.json:2:4: number out of range: -1e400 does not fit in a double");
}

// Opens `depth` arrays inside each other under "x", then closes them.
std::string nested_arrays(std::size_t depth) {
  return "{\"x\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
}

TEST(JsonDocument, NestingUpToTheLimitIsRead) {
  // The top-level object is one level: kMaxJsonNesting - 1 arrays inside it reach the limit.
  const auto doc = parse_json_text(nested_arrays(kMaxJsonNesting - 1), "s.json");
  EXPECT_TRUE(doc.root["x"].is_array());
}

TEST(JsonDocument, NestingPastTheLimitIsAnErrorAtItsBracket) {
  // {"x": [[[... : the 65th level opens with the 64th '[', at column 7 + 63 = 70.
  const auto problems = problems_of_text(nested_arrays(kMaxJsonNesting));
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0],
            "s.json:1:70: arrays and objects nested more than 64 deep; a study or design needs "
            "only a few levels");
}

TEST(JsonDocument, SeventyThousandNestedArraysAreAnErrorNotACrash) {
  const auto problems = problems_of_text("{\n\"a\": \"[[{\",\n\"x\":" + nested_arrays(70000));
  ASSERT_EQ(problems.size(), 1U);
  // Brackets inside the string do not count: line 3 is "x":{"x": [[[..., its first '[' (column
  // 11) opens the third level (after the document and the object under "x"), so the 63rd, at
  // column 11 + 62 = 73, opens the 65th.
  EXPECT_TRUE(Contains(problems[0], "s.json:3:73: arrays and objects nested more than 64 deep"));
}

TEST(JsonDocument, WholeNumbersADoubleCannotHoldAreErrors) {
  // 2^53 + 1, 2^64 - 1 (a uint64), 2^64 + 1 (past uint64: nlohmann reads a double), and
  // -(2^63 + 1) (past int64).
  const auto problems = problems_of_text(
      R"({"a": 9007199254740993, "b": [1, 18446744073709551615], "c": 18446744073709551617,)"
      R"( "d": -9223372036854775809})");
  ASSERT_EQ(problems.size(), 4U);
  const std::string rule =
      "; not exactly representable: beyond 2^53 = 9007199254740992 a double holds only some "
      "whole numbers, and this one would read as ";
  EXPECT_EQ(problems[0], "s.json: /a = 9007199254740993" + rule + "9007199254740992");
  EXPECT_EQ(problems[1], "s.json: /b/1 = 18446744073709551615" + rule + "18446744073709551616");
  EXPECT_EQ(problems[2], "s.json: /c = 18446744073709551617" + rule + "18446744073709551616");
  EXPECT_EQ(problems[3], "s.json: /d = -9223372036854775809" + rule + "-9223372036854775808");
}

TEST(JsonDocument, WholeNumbersADoubleHoldsAreRead) {
  // 2^53, 2^60, 2^64 (past uint64, exact as a double), -2^63, and a fraction or an exponent,
  // which are not written as whole numbers.
  const auto doc = parse_json_text(
      R"({"a": 9007199254740992, "b": 1152921504606846976, "c": 18446744073709551616,)"
      R"( "d": -9223372036854775808, "e": 9007199254740993.0, "f": 1e30})",
      "s.json");
  EXPECT_EQ(doc.root["a"].get<double>(), 0x1p53);
  EXPECT_EQ(doc.root["b"].get<double>(), 0x1p60);
  EXPECT_EQ(doc.root["c"].get<double>(), 0x1p64);
  EXPECT_EQ(doc.root["d"].get<double>(), -0x1p63);
}

TEST(JsonDocument, NegativeZeroFloatKeepsItsSign) {
  // Characterises nlohmann: "-0.0" stays a negative double, "-0" becomes integer 0.
  const auto doc = parse_json_text(R"({"f": -0.0, "i": -0})", "s.json");
  EXPECT_TRUE(std::signbit(doc.root["f"].get<double>()));
  EXPECT_TRUE(doc.root["i"].is_number_integer());
  EXPECT_EQ(doc.root["i"].get<int>(), 0);
}

TEST(JsonDocument, DuplicateKeyIsReportedWithPointer) {
  const auto problems =
      problems_of_text(R"({"parameters": {"front_pulley_teeth": 12, "front_pulley_teeth": 14}})");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0],
            "s.json: /parameters/front_pulley_teeth: duplicate key \"front_pulley_teeth\"; each "
            "key may appear once");
}

TEST(JsonDocument, NestedDuplicateInsideArrayHasExactPointer) {
  const auto problems = problems_of_text(
      R"({"a": {"b": [{"c": 1, "c": 2}, {"c": 3}], "z": [[], [{"q": 0, "q": 1}]]}})");
  ASSERT_EQ(problems.size(), 2U);
  EXPECT_TRUE(Contains(problems[0], "s.json: /a/b/0/c: duplicate key \"c\""));
  EXPECT_TRUE(Contains(problems[1], "s.json: /a/z/1/0/q: duplicate key \"q\""));
}

TEST(JsonDocument, PointerTokensAreEscaped) {
  const auto problems = problems_of_text(R"({"a/b": {"m~n": 1, "m~n": 2}})");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_TRUE(Contains(problems[0], "s.json: /a~1b/m~0n: duplicate key \"m~n\""));
}

TEST(JsonDocument, EveryDuplicateIsReportedInOrder) {
  const auto problems = problems_of_text(R"({"x": 1, "y": 2, "x": 3, "y": 4, "x": 5})");
  ASSERT_EQ(problems.size(), 3U);
  EXPECT_TRUE(Contains(problems[0], "/x: duplicate"));
  EXPECT_TRUE(Contains(problems[1], "/y: duplicate"));
  EXPECT_TRUE(Contains(problems[2], "/x: duplicate"));
}

TEST(JsonDocument, DuplicateInFileUsesFilePath) {
  const TempPath file;
  file.write("{\"a\": 1,\n \"a\": 2}\n");
  const auto problems = problems_of_file(file.path());
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0],
            file.path().string() + ": /a: duplicate key \"a\"; each key may appear once");
}

TEST(JsonDocument, TopLevelMustBeAnObject) {
  EXPECT_EQ(problems_of_text("[1, 2]").at(0),
            "s.json: top level is an array; expected a JSON object");
  EXPECT_EQ(problems_of_text("\"x\"").at(0),
            "s.json: top level is a string; expected a JSON object");
  EXPECT_EQ(problems_of_text("3.5").at(0), "s.json: top level is a number; expected a JSON object");
  EXPECT_EQ(problems_of_text("true").at(0),
            "s.json: top level is a boolean; expected a JSON object");
  EXPECT_EQ(problems_of_text("null").at(0), "s.json: top level is null; expected a JSON object");
}

TEST(JsonDocument, DescribeJsonValueIsCompact) {
  EXPECT_EQ(describe_json_value(json("COBYLA2")), "\"COBYLA2\"");
  EXPECT_EQ(describe_json_value(json(0.1)), "0.1");
  EXPECT_EQ(describe_json_value(json(1.0)), "1.0");
  EXPECT_EQ(describe_json_value(json(-19)), "-19");
  EXPECT_EQ(describe_json_value(json::parse(R"({"from": 1, "to": [2, 3]})")),
            R"({"from":1,"to":[2,3]})");
  EXPECT_EQ(describe_json_value(json(std::nan(""))), "nan");
  EXPECT_EQ(describe_json_value(json(-HUGE_VAL)), "-inf");
}

TEST(JsonDocument, DescribeJsonValueTruncatesLongValues) {
  json big = json::array();
  for (int i = 0; i < 100; ++i) big.push_back(i);
  const std::string s = describe_json_value(big);
  EXPECT_LE(s.size(), 60U);
  EXPECT_EQ(s.substr(0, 7), "[0,1,2,");
  EXPECT_EQ(s.substr(s.size() - 3), "...");
  const std::string long_string = describe_json_value(json(std::string(100, 'a')));
  EXPECT_LE(long_string.size(), 61U);
  EXPECT_EQ(long_string.front(), '"');
  EXPECT_EQ(long_string.substr(long_string.size() - 4), "...\"");
}

TEST(JsonDocument, EscapePointerToken) {
  EXPECT_EQ(escape_pointer_token("plain"), "plain");
  EXPECT_EQ(escape_pointer_token("a~/b"), "a~0~1b");
  EXPECT_EQ(escape_pointer_token("~1"), "~01");  // "~" first, so "~1" does not decode to "/"
  EXPECT_EQ(escape_pointer_token(""), "");
}

}  // namespace
}  // namespace drivesweep
