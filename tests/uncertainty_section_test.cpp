#include "drivesweep/study/uncertainty.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <string>

#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/sobol_sequence.hpp"
#include "drivesweep/study/study.hpp"
#include "support/problems.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using ::testing::ElementsAre;

TEST(UncertaintySection, AStudyWithoutTheBlockHasNone) {
  EXPECT_FALSE(test::study_from(R"({"parameters": {"gearbox_reduction": [15, 19]}})")
                   .uncertainty.has_value());
}

TEST(UncertaintySection, ReadsValuesAndDistributionsInParameterOrder) {
  const Study s = test::study_from(R"({
    "parameters": {"gearbox_reduction": [15, 19], "friction_coefficient": 0.9},
    "uncertainty": {"parameters": {
        "drivetrain_efficiency": {"distribution": "triangular", "from": 0.7, "mode": 0.8, "to": 0.9},
        "friction_coefficient": {"from": 0.7, "to": 1.1, "count": 3}},
      "samples": 32, "seed": 9, "sampling": "random"}})");
  ASSERT_TRUE(s.uncertainty.has_value());
  const Uncertainty& u = *s.uncertainty;
  ASSERT_EQ(u.parameters.size(), 2u);
  EXPECT_EQ(u.parameters[0].parameter->name, "friction_coefficient");
  EXPECT_THAT(u.parameters[0].values, ElementsAre(0.7, 0.9, 1.1));
  EXPECT_FALSE(u.parameters[0].distribution.has_value());
  ASSERT_TRUE(u.parameters[1].distribution.has_value());
  EXPECT_EQ(u.parameters[1].distribution->kind, DistributionKind::triangular);
  EXPECT_EQ(u.parameters[1].distribution->mode, 0.8);
  EXPECT_EQ(u.parameters[1].written, "triangular(0.7, 0.8, 0.9)");
  EXPECT_EQ(u.samples, 32u);
  EXPECT_EQ(u.seed, 9u);
  EXPECT_EQ(u.sampling, Sampling::random);
  EXPECT_EQ(u.distribution_count(), 1u);
  EXPECT_EQ(u.scenario_count(), 96.0);
  // The nominal value stays the study's own.
  EXPECT_EQ(s.base.friction_coefficient, 0.9);
}

TEST(UncertaintySection, DefaultsAreSobolWithSeedZero) {
  const Study s = test::study_from(R"({"uncertainty": {"parameters": {
      "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1}},
      "samples": 4}})");
  ASSERT_TRUE(s.uncertainty.has_value());
  EXPECT_EQ(s.uncertainty->sampling, Sampling::sobol);
  EXPECT_EQ(s.uncertainty->seed, 0u);
}

// Problems are reported all at once, each at its pointer (one per parameter here).
TEST(UncertaintySection, ReportsEveryProblemAtOnce) {
  const auto problems = test::study_problems(R"({
    "parameters": {"gearbox_reduction": [15, 19]},
    "uncertainty": {"parameters": {"gearbox_reduction": [12],
        "speed_factor": {"distribution": "normal", "mean": 0.9, "sd": -1},
        "friction_coefficient": [0.5, 0]}, "samples": 4}})");
  EXPECT_THAT(
      problems,
      ElementsAre(::testing::HasSubstr("/uncertainty/parameters/friction_coefficient/1 = 0"),
                  ::testing::HasSubstr("/uncertainty/parameters/gearbox_reduction: is swept"),
                  ::testing::HasSubstr("/uncertainty/parameters/speed_factor/sd = -1")));
}

// Sobol draws one dimension per distribution, and only real-valued parameters take one: the
// direction numbers must cover them all.
TEST(UncertaintySection, SobolCoversEveryRealValuedParameter) {
  std::size_t real_valued = 0;
  for (const ParameterInfo& p : parameter_table()) real_valued += p.is_integer ? 0U : 1U;
  EXPECT_LE(real_valued, kSobolMaxDimensions);
}

// Every table, plot and note of an uncertain study labels a value across the scenarios so.
TEST(RobustStatistic, LabelPutsTheStatisticBeforeTheName) {
  using Kind = RobustStatistic::Kind;
  EXPECT_EQ(statistic_label(RobustStatistic{Kind::worst, 0}, "time_to_distance_s"),
            "worst time_to_distance_s");
  EXPECT_EQ(statistic_label(RobustStatistic{Kind::mean, 0}, "top mph"), "mean top mph");
  EXPECT_EQ(statistic_label(RobustStatistic{Kind::percentile, 90}, "push N"), "p90 push N");
  EXPECT_EQ(statistic_label(RobustStatistic{Kind::percentile, 97.5}, "time s"), "p97.5 time s");
  EXPECT_EQ(statistic_label(std::nullopt, "time_to_distance_s"), "time_to_distance_s");
}

}  // namespace
}  // namespace drivesweep
