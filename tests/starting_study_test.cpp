// Tests of the study `drivesweep init` writes (src/study/starting_study.cpp): read back by the
// loader as a user's file would be, every parameter of its model at the parameter table's
// default and described with its unit, and an example for each parameter required without a
// default, so that a parameter added to the table cannot be missed.

#include "drivesweep/study/starting_study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/json_layout.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep {
namespace {

using json = nlohmann::ordered_json;

Study loaded(const json& j, const std::string& file) {
  return load_study(parse_json_text(readable_json(j), file));
}

TEST(StartingStudy, EveryParameterOfEachModelIsAtItsDefaultAndDescribed) {
  for (DriveModel model : {DriveModel::spec, DriveModel::physical}) {
    SCOPED_TRACE(std::string(to_string(model)));
    const json j = starting_study({.name = "my-robot", .model = model, .parts_file = {}});
    const Study study = loaded(j, "my-robot.json");
    EXPECT_EQ(study.name, "my-robot");
    EXPECT_EQ(study.simulation.model, model);
    const std::string description = j["description"];
    for (const ParameterInfo& p : parameter_table()) {
      const std::string line = "\n- " + std::string(p.name);
      if (!uses(model, p)) {
        EXPECT_EQ(description.find(line + " "), std::string::npos) << p.name;
        EXPECT_FALSE(j["parameters"].contains(p.name)) << p.name;
        continue;
      }
      const std::string with_unit = p.unit.empty() ? line : line + " (" + std::string(p.unit) + ")";
      EXPECT_NE(description.find(with_unit + ", "), std::string::npos) << p.name;
      const auto value = default_value(p);
      if (!value || !j["parameters"].contains(p.name) || !j["parameters"][p.name].is_number()) {
        continue;
      }
      EXPECT_EQ(j["parameters"][p.name].get<double>(), *value) << p.name;
    }
    // The base design the loader builds is the table's defaults (Design{}) where the study
    // does not sweep.
    EXPECT_EQ(study.base.total_weight_lb, Design{}.total_weight_lb);
    EXPECT_EQ(study.base.gearbox_reduction, Design{}.gearbox_reduction);
  }
}

TEST(StartingStudy, EveryParameterRequiredWithoutADefaultHasAnExampleValue) {
  for (const ParameterInfo& p : parameter_table()) {
    if (p.is_optional || default_value(p)) continue;
    const auto example = starting_value(p);
    ASSERT_TRUE(example) << p.name << " is required, has no default and no example in init";
    EXPECT_TRUE(parameter_rule_violation(p, *example).empty()) << p.name;
    EXPECT_TRUE(implausibility(p, *example).empty()) << p.name;
  }
}

// Its constraints are those of the spec author's question, its objective the time to 16 ft,
// over a small grid of driven pulleys and wheels: 9 x 13 x 3 x 3 designs.
TEST(StartingStudy, ItAsksTheSpecsQuestionOverASmallGrid) {
  const Study study =
      loaded(starting_study({.name = "r", .model = DriveModel::spec, .parts_file = {}}), "r.json");
  ASSERT_TRUE(study.constraints.ride_height);
  EXPECT_EQ(study.constraints.ride_height->rear_radius_minus_front_radius_in, 0.5);
  ASSERT_TRUE(study.constraints.wheel_speed_match);
  EXPECT_EQ(study.constraints.wheel_speed_match->max_mismatch_percent, 0.5);
  ASSERT_EQ(study.constraints.limits.size(), 1u);
  EXPECT_EQ(study.constraints.limits[0].metric, Metric::traction_ratio);
  EXPECT_EQ(study.constraints.limits[0].min, 1.0);
  ASSERT_TRUE(study.objective);
  EXPECT_EQ(study.objective->metric, Metric::time_to_distance_s);
  ASSERT_TRUE(study.distance_m);
  EXPECT_DOUBLE_EQ(*study.distance_m, 16 * 0.3048);
  double designs = 1;
  for (const ParameterAxis& a : study.axes) designs *= static_cast<double>(a.values.size());
  EXPECT_EQ(designs, 9.0 * 13 * 3 * 3);
  EXPECT_TRUE(study.baseline);
}

TEST(StartingStudy, WithPartsItReadsItsPartsFileBesideIt) {
  const auto dir = std::filesystem::temp_directory_path() / "drivesweep-starting-study-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bot-parts.json") << readable_json(starting_parts());
  std::ofstream(dir / "bot.json") << readable_json(
      starting_study({.name = "bot", .model = DriveModel::spec, .parts_file = "bot-parts.json"}));
  const Study study = load_study_file(dir / "bot.json");
  EXPECT_TRUE(study.constraints.weight);
  EXPECT_FALSE(study.baseline);
  std::size_t part_axes = 0;
  for (const ParameterAxis& a : study.axes) part_axes += a.is_part_axis() ? 1u : 0u;
  EXPECT_GE(part_axes, 5u);
  std::filesystem::remove_all(dir);
}

TEST(ReadableJson, KeepsShortScalarArraysAndObjectsOnOneLine) {
  const json j = {{"a", {{"from", 16.0}, {"to", 24.0}}},
                  {"b", json::array({2.0, 2.5, 3.0})},
                  {"c", {{"d", json::array({json{{"e", 1}}})}}}};
  EXPECT_EQ(readable_json(j),
            "{\n"
            "  \"a\": {\"from\": 16, \"to\": 24},\n"
            "  \"b\": [2, 2.5, 3],\n"
            "  \"c\": {\n"
            "    \"d\": [\n"
            "      {\"e\": 1}\n"
            "    ]\n"
            "  }\n"
            "}\n");
}

}  // namespace
}  // namespace drivesweep
