// The generated parts of the study schema (src/study/study_schema.cpp): the names, bounds and
// enums come from the tables. tests/check_schema.py checks the whole schema against the loader
// with a real validator.

#include "drivesweep/study/study_schema.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

TEST(StudySchema, NamesEveryParameterWithItsHardBounds) {
  const auto schema = study_schema();
  const auto& properties = schema["properties"]["parameters"]["properties"];
  ASSERT_EQ(properties.size(), parameter_table().size());
  for (const ParameterInfo& p : parameter_table()) {
    const std::string name(p.name);
    ASSERT_TRUE(properties.contains(name)) << name;
    const auto& number = schema["definitions"][name];
    EXPECT_EQ(number["type"], p.is_integer ? "integer" : "number") << name;
    EXPECT_EQ(number["minimum"].get<double>(), p.hard.min) << name;
    EXPECT_EQ(number["maximum"].get<double>(), p.hard.max) << name;
    EXPECT_NE(properties[name]["description"].get<std::string>().find(p.description),
              std::string::npos)
        << name;
  }
  // The wheel's limits, written out: > 0, 0.001 to 10000 in.
  const auto& wheel = schema["definitions"]["front_wheel_diameter_in"];
  EXPECT_EQ(wheel["exclusiveMinimum"], 0);
  EXPECT_EQ(wheel["maximum"].get<double>(), 10000.0);
}

TEST(StudySchema, MetricsAreTheObjectivesAndLimitsChoices) {
  const auto schema = study_schema();
  std::vector<std::string> metrics;
  for (const MetricInfo& m : metric_table()) metrics.emplace_back(m.name);
  const auto& objective = schema["properties"]["objective"]["properties"];
  EXPECT_EQ(objective["minimize"]["enum"].get<std::vector<std::string>>(), metrics);
  EXPECT_EQ(objective["maximize"]["enum"].get<std::vector<std::string>>(), metrics);
  const auto& limit = schema["properties"]["constraints"]["properties"]["limits"]["items"];
  EXPECT_EQ(limit["properties"]["metric"]["enum"].get<std::vector<std::string>>(), metrics);
}

TEST(StudySchema, IsThatShippedInTheRepository) {
  const std::string shipped =
      test::file_text(test::studies_dir() / ".." / "schema" / "study.schema.json");
  EXPECT_EQ(shipped, study_schema().dump(2) + "\n")
      << "regenerate it: build/release/drivesweep schema > schema/study.schema.json";
}

}  // namespace
}  // namespace drivesweep
