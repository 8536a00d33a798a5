// Tests of the study hash: the fingerprint of every document a study is read from, the study's
// own, its parts file's and its baseline design file's, in that order (the expected values are
// the fingerprints of those documents as parsed here, not as the loader read them).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/json_fingerprint.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep {
namespace {

const char* const kParts =
    R"({"motor": [{"name": "A", "mass_g": 100, "parameters": {"motor_kv_rpm_per_volt": 200}},
                  {"name": "B", "mass_g": 120, "parameters": {"motor_kv_rpm_per_volt": 250}}]})";
const char* const kDesign = R"({"parameters": {"current_limit_a": 70}})";
const char* const kObjective =
    R"("objective": {"minimize": "time_to_distance_s", "distance_ft": 16})";

// Writes the parts and design files into a fresh folder, there loads the study text as
// study.json, and removes the folder after the test.
class StudyHash : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("drivesweep-study-hash-test-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "parts.json") << kParts;
    std::ofstream(dir_ / "design.json") << kDesign;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  Study load(const std::string& study_text) {
    std::ofstream(dir_ / "study.json") << study_text;
    return load_study_file(dir_ / "study.json");
  }

  std::filesystem::path dir_;
};

std::uint64_t fingerprint_of(std::initializer_list<const char*> texts) {
  nlohmann::json documents = nlohmann::json::array();
  for (const char* t : texts) documents.push_back(nlohmann::json::parse(t));
  return json_fingerprint(documents);
}

TEST_F(StudyHash, AStudyAloneIsTheFingerprintOfItsOwnDocument) {
  const std::string text =
      std::string(R"({"parameters": {"current_limit_a": [60, 80]}, )") + kObjective + "}";
  EXPECT_EQ(load(text).hash, json_fingerprint(nlohmann::json::parse(text)));
}

TEST_F(StudyHash, APartsFileIsCoveredAfterTheStudy) {
  const std::string text =
      std::string(R"({"parts": "parts.json", "parameters": {"motor": "all"}, )") + kObjective + "}";
  EXPECT_EQ(load(text).hash, fingerprint_of({text.c_str(), kParts}));
}

TEST_F(StudyHash, ABaselineDesignFileIsCoveredAfterTheStudy) {
  const std::string text = std::string(R"({"parameters": {"current_limit_a": [60, 80]}, )") +
                           kObjective + R"(, "baseline": "design.json"})";
  EXPECT_EQ(load(text).hash, fingerprint_of({text.c_str(), kDesign}));
}

TEST_F(StudyHash, BothFilesAreCoveredThePartsFirst) {
  const std::string text = std::string(R"({"parts": "parts.json", "parameters": {"motor": "all",
      "current_limit_a": [60, 80]}, )") +
                           kObjective + R"(, "baseline": "design.json"})";
  const Study s = load(text);
  EXPECT_EQ(s.hash, fingerprint_of({text.c_str(), kParts, kDesign}));
  EXPECT_NE(s.hash, fingerprint_of({text.c_str(), kDesign, kParts}));
}

}  // namespace
}  // namespace drivesweep
