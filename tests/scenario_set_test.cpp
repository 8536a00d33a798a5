#include "drivesweep/sweep/scenario_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "drivesweep/model/parameters.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// The uncertainty block of a study whose parameters are the shipped sweep's defaults.
Uncertainty uncertainty_from(const std::string& block) {
  const Study s = test::study_from(R"({"uncertainty": )" + block + "}");
  EXPECT_TRUE(s.uncertainty.has_value());
  return s.uncertainty.value_or(Uncertainty{});
}

std::vector<double> scenario(const ScenarioSet& set, std::uint64_t i) {
  std::vector<double> v(set.parameter_count());
  set.values(i, v);
  return v;
}

// Scenario values form a grid in parameter_table order (friction before efficiency), the
// last parameter fastest.
TEST(ScenarioSet, ValueListsFormAGridLastParameterFastest) {
  const ScenarioSet set(uncertainty_from(
      R"({"parameters": {"drivetrain_efficiency": [0.8, 0.9],
                         "friction_coefficient": [0.7, 0.9, 1.1]}})"));
  ASSERT_EQ(set.size(), 6u);
  EXPECT_EQ(set.parameter(0).parameter->name, "friction_coefficient");
  const std::vector<std::vector<double>> expected{{0.7, 0.8}, {0.7, 0.9}, {0.9, 0.8},
                                                  {0.9, 0.9}, {1.1, 0.8}, {1.1, 0.9}};
  for (std::uint64_t i = 0; i < 6; ++i) EXPECT_EQ(scenario(set, i), expected[i]) << i;
}

TEST(ScenarioSet, ApplyPutsTheScenarioIntoTheDesign) {
  const ScenarioSet set(
      uncertainty_from(R"({"parameters": {"friction_coefficient": [0.7, 1.1]}})"));
  Design d;
  const double weight = d.total_weight_lb;
  set.apply(1, d);
  EXPECT_EQ(d.friction_coefficient, 1.1);
  EXPECT_EQ(d.total_weight_lb, weight);
}

// A digital shift keeps the Sobol points' stratification: 16 uniform draws put one value in
// each sixteenth of [0.7, 1.1], whatever the seed.
TEST(ScenarioSet, SobolDrawsStratifyTheRange) {
  for (const int seed : {0, 1, 12345}) {
    const ScenarioSet set(uncertainty_from(
        R"({"parameters": {"friction_coefficient": {"distribution": "uniform", "from": 0.7,
            "to": 1.1}}, "samples": 16, "seed": )" +
        std::to_string(seed) + "}"));
    ASSERT_EQ(set.size(), 16u);
    std::vector<int> hits(16, 0);
    for (std::uint64_t i = 0; i < 16; ++i) {
      const double x = scenario(set, i)[0];
      ASSERT_GT(x, 0.7);
      ASSERT_LT(x, 1.1);
      ++hits[static_cast<std::size_t>((x - 0.7) / 0.4 * 16)];
    }
    for (const int h : hits) EXPECT_EQ(h, 1) << "seed " << seed;
  }
}

TEST(ScenarioSet, SeedChangesTheDrawsAndTheSameSeedRepeatsThem) {
  const std::string base =
      R"({"parameters": {"friction_coefficient": {"distribution": "normal", "mean": 0.9,
          "sd": 0.1}}, "samples": 8, "sampling": "random", "seed": )";
  const ScenarioSet a(uncertainty_from(base + "7}"));
  const ScenarioSet b(uncertainty_from(base + "7}"));
  const ScenarioSet c(uncertainty_from(base + "8}"));
  for (std::uint64_t i = 0; i < 8; ++i) {
    EXPECT_EQ(scenario(a, i), scenario(b, i));
    EXPECT_NE(scenario(a, i), scenario(c, i));
  }
}

// Pseudo-random draws: 4096 uniform draws fill each tenth of the range with about 410
// (binomial sd about 19; 6 sd either side).
TEST(ScenarioSet, RandomDrawsAreSpreadEvenly) {
  const ScenarioSet set(uncertainty_from(
      R"({"parameters": {"drivetrain_efficiency": {"distribution": "uniform", "from": 0.5,
          "to": 1}}, "samples": 4096, "sampling": "random", "seed": 3})"));
  std::vector<int> hits(10, 0);
  for (std::uint64_t i = 0; i < set.size(); ++i) {
    ++hits[std::min<std::size_t>(9, static_cast<std::size_t>((scenario(set, i)[0] - 0.5) * 20))];
  }
  for (const int h : hits) {
    EXPECT_GT(h, 410 - 6 * 19);
    EXPECT_LT(h, 410 + 6 * 19);
  }
}

// Every grid point of the value lists is crossed with the same draws (common random numbers).
TEST(ScenarioSet, ValueGridIsCrossedWithTheSameDraws) {
  const ScenarioSet set(uncertainty_from(
      R"({"parameters": {"friction_coefficient": [0.7, 1.1],
          "drivetrain_efficiency": {"distribution": "triangular", "from": 0.7, "mode": 0.8,
          "to": 0.9}}, "samples": 4})"));
  ASSERT_EQ(set.size(), 8u);
  for (std::uint64_t k = 0; k < 4; ++k) {
    const std::vector<double> low = scenario(set, k);
    const std::vector<double> high = scenario(set, 4 + k);
    EXPECT_EQ(low[0], 0.7);
    EXPECT_EQ(high[0], 1.1);
    EXPECT_EQ(low[1], high[1]);
    EXPECT_GE(low[1], 0.7);
    EXPECT_LE(low[1], 0.9);
  }
}

// A normal truncated to the efficiency's rule (0, 1] never draws past 1.
TEST(ScenarioSet, NormalDrawsMeetTheParametersRule) {
  const ScenarioSet set(uncertainty_from(
      R"({"parameters": {"drivetrain_efficiency": {"distribution": "normal", "mean": 0.97,
          "sd": 0.05}}, "samples": 512})"));
  const ParameterInfo& eta = *find_parameter("drivetrain_efficiency");
  for (std::uint64_t i = 0; i < set.size(); ++i) {
    EXPECT_EQ(parameter_rule_violation(eta, scenario(set, i)[0]), "") << i;
  }
}

}  // namespace
}  // namespace drivesweep
