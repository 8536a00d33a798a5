#include "drivesweep/io/json_fingerprint.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "drivesweep/io/json_document.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

using nlohmann::json;

// FNV-1a of a whole text with the 64-bit prime 2^40 + 2^8 + 0xb3 and drivesweep's offset basis
// (1469598103934665603, the published 14695981039346656037 without its last digit).
std::uint64_t fnv1a_of(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

TEST(JsonFingerprint, IsTheHashOfTheCompactDumpOnEveryStudyAndTestFile) {
  int files = 0;
  for (const std::filesystem::path& dir :
       {test::studies_dir(), test::test_data_path("good"), test::test_data_path("search"),
        test::test_data_path("report"), test::test_data_path("prune")}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      const JsonDocument doc = read_json_file(entry.path());
      EXPECT_EQ(json_fingerprint(doc.root), fnv1a_of(doc.root.dump())) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 20);
}

TEST(JsonFingerprint, KeepsTheHashEarlierResultsGaveAStudy) {
  // results.json's "study_hash" for studies/shear-force.json from drivesweep 0.1.0 before the
  // fingerprint was computed without recursion.
  const JsonDocument doc = read_json_file(test::study_path("shear-force.json"));
  EXPECT_EQ(json_fingerprint(doc.root), 0x7cbed236fb97cb8bULL);
}

TEST(JsonFingerprint, CoversEveryKindOfValue) {
  const json v = json::parse(
      R"({"z": [], "a": {}, "s": "tab\t\"quote\" \u0001 é", "n": null, "t": true, "f": false,)"
      R"( "i": -19, "u": 18446744073709551615, "d": 0.1, "e": 1e-05, "w": 30.0,)"
      R"( "nest": [[1, {"b": [2, {}]}], []]})");
  EXPECT_EQ(json_fingerprint(v), fnv1a_of(v.dump()));
  EXPECT_EQ(json_fingerprint(json(42)), fnv1a_of("42"));
}

TEST(JsonFingerprint, DeepNestingNeedsNoRecursion) {
  // 200000 arrays inside each other: dump() would recurse that deep; the fingerprint does not.
  constexpr std::size_t kDepth = 200000;
  json v = json::array();
  for (std::size_t i = 1; i < kDepth; ++i) {
    json outer = json::array();
    outer.push_back(std::move(v));
    v = std::move(outer);
  }
  EXPECT_EQ(json_fingerprint(v), fnv1a_of(std::string(kDepth, '[') + std::string(kDepth, ']')));
}

}  // namespace
}  // namespace drivesweep
