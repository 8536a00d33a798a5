// Tests of the "match" block of a study or design file (study/match_section.hpp): its segments
// in the model's units, converted here by hand (16 ft = 4.8768 m, 180 deg = pi rad), and when a
// study computes the match model's metrics at all. Its bad input is tests/data/bad/cases.cmake's
// (cli.bad.match_*).

#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <string>

#include "drivesweep/model/match.hpp"
#include "drivesweep/study/match_inputs.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "support/paths.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::study_from;

constexpr const char* kThermal = R"("motor_resistance_ohm": 0.05,
    "motor_winding_to_case_k_per_w": 0.5, "motor_case_to_ambient_k_per_w": 4,
    "motor_heat_capacity_j_per_k": 20, "motor_case_heat_capacity_j_per_k": 90)";

std::string physical_study(const std::string& parameters, const std::string& rest) {
  return R"({"model": "physical", "parameters": {)" + parameters + "}" + rest +
         R"(, "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})";
}

TEST(MatchSection, ReadsEverySegmentKindInTheModelsUnits) {
  const Study s = study_from(
      physical_study(std::string(kThermal) + R"(, "wheelbase_in": 8, "track_width_in": 12)",
                     R"(, "match": {"duration_s": 150, "cycle": [{"sprint_ft": 16}, {"sprint_m": 3},
          {"push_s": 2.5}, {"turn_deg": 180}, {"rest_s": 2}]})"));
  ASSERT_TRUE(s.simulation.match);
  const Match& m = *s.simulation.match;
  EXPECT_EQ(m.duration_s, 150.0);
  ASSERT_EQ(m.cycle.size(), 5u);
  using Kind = MatchSegment::Kind;
  EXPECT_EQ(m.cycle[0].kind, Kind::sprint);
  EXPECT_DOUBLE_EQ(m.cycle[0].amount, 16 * 0.3048);
  EXPECT_EQ(m.cycle[1].kind, Kind::sprint);
  EXPECT_EQ(m.cycle[1].amount, 3.0);
  EXPECT_EQ(m.cycle[2].kind, Kind::push);
  EXPECT_EQ(m.cycle[2].amount, 2.5);
  EXPECT_EQ(m.cycle[3].kind, Kind::turn);
  EXPECT_DOUBLE_EQ(m.cycle[3].amount, std::numbers::pi);
  EXPECT_EQ(m.cycle[4].kind, Kind::rest);
  EXPECT_EQ(m.cycle[4].amount, 2.0);
  EXPECT_TRUE(s.simulation.match_model_metrics);
}

TEST(MatchSection, AStudyWithNoneOfTheMatchModelComputesNoneOfItsMetrics) {
  // The shipped physical sweep names no match-model metric and gives none of its inputs.
  const Study shipped = load_study_file(test::study_path("physical-sweep.json"));
  EXPECT_FALSE(shipped.simulation.match);
  EXPECT_FALSE(shipped.simulation.match_model_metrics);
  // A heat capacity alone (the sprint's temperature rise) asks for nothing more either.
  const Study rise = study_from(
      physical_study(R"("motor_resistance_ohm": 0.05, "motor_heat_capacity_j_per_k": 20)", ""));
  EXPECT_FALSE(rise.simulation.match_model_metrics);
}

TEST(MatchSection, AFootprintOrANamedMetricAsksForTheMatchModelsMetrics) {
  const Study footprint = study_from(physical_study(
      R"("motor_resistance_ohm": 0.05, "wheelbase_in": 8, "track_width_in": 12)", ""));
  EXPECT_TRUE(footprint.simulation.match_model_metrics);
  EXPECT_FALSE(footprint.simulation.match);
  const Study named =
      study_from(physical_study(R"("motor_resistance_ohm": 0.05)",
                                R"(, "constraints": {"limits": [{"metric": "push_phase_current_a",
                          "max": 60}]})"));
  EXPECT_TRUE(named.simulation.match_model_metrics);
}

TEST(MatchSection, TheInputsSayWhatEachMetricStillNeeds) {
  const Study s = study_from(
      physical_study(R"("motor_resistance_ohm": 0.05, "motor_winding_to_case_k_per_w": 0.5)", ""));
  const MatchModelInputs in = match_model_inputs(s);
  EXPECT_FALSE(in.match);
  EXPECT_EQ(in.missing_thermal, "motor_case_to_ambient_k_per_w");
  EXPECT_EQ(unmet_match_model_need(Metric::push_phase_current_a, in), "");
  EXPECT_EQ(unmet_match_model_need(Metric::push_time_to_winding_limit_s, in),
            "push_time_to_winding_limit_s needs motor_case_to_ambient_k_per_w (the motor's "
            "thermal network)");
  EXPECT_EQ(unmet_match_model_need(Metric::pivot_turn_rate_deg_per_s, in),
            "pivot_turn_rate_deg_per_s needs wheelbase_in and track_width_in (the wheels' "
            "footprint)");
  EXPECT_EQ(unmet_match_model_need(Metric::match_sprints, in),
            "match_sprints needs a \"match\" block (its duration and cycle of segments)");
  EXPECT_EQ(unmet_match_model_need(Metric::time_to_distance_s, in), "");
}

TEST(MatchSection, ADesignFilesMatchIsWhatSimulateRuns) {
  const Study d = study_from(physical_study(
      kThermal, R"(, "match": {"duration_s": 30, "cycle": [{"sprint_ft": 16}, {"rest_s": 1}]})"));
  ASSERT_TRUE(d.simulation.match);
  EXPECT_EQ(d.simulation.match->duration_s, 30.0);
  // A copy of the study shares its match: the settings' pointer stays good in the copy alone.
  std::optional<Study> original = d;
  const Study copy = *original;
  original.reset();
  ASSERT_EQ(copy.simulation.match, copy.match.get());
  EXPECT_EQ(copy.simulation.match->duration_s, 30.0);
}

}  // namespace
}  // namespace drivesweep
