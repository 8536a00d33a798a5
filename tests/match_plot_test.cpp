// Tests of the match plot's data (src/report/match_plot.cpp): ranked designs whose temperatures
// coincide share one line labelled with their ranks, and a design whose match differs keeps a
// line of its own, with the peak run_match gives it.

#include "drivesweep/report/match_plot.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/sweep/candidate.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using json = nlohmann::ordered_json;

// A physical robot with a thermal network and a 20 s match of sprints and rests.
const Study& match_study() {
  static const Study s = test::study_from(R"({"name": "match plot", "model": "physical",
    "parameters": {"motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8,
      "battery_resistance_ohm": 0.015, "motor_winding_to_case_k_per_w": 0.5,
      "motor_case_to_ambient_k_per_w": 4, "motor_heat_capacity_j_per_k": 20,
      "motor_case_heat_capacity_j_per_k": 90, "motor_max_winding_temperature_c": 120,
      "current_limit_a": [20, 40]},
    "match": {"duration_s": 20, "cycle": [{"sprint_ft": 16}, {"rest_s": 2}]},
    "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": 5.0},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  return s;
}

Candidate ranked(std::size_t rank, const Design& d) {
  Candidate c;
  c.rank = rank;
  c.design = d;
  return c;
}

std::string peak_label(const std::string& ranks, const Design& d) {
  const MatchOutcome o = run_match(d, match_study().simulation, *match_study().simulation.match);
  return ranks + ": peak " + format_significant(o.peak_winding_c, 4) + " C";
}

// #1 and #2 differ in the rear wheel alone, which the match does not read; #3 has half the
// current limit, so its motor heats less.
TEST(MatchPlot, DesignsWhoseTemperaturesCoincideShareALineLabelledWithTheirRanks) {
  const Study& study = match_study();
  Design first = study.base;
  first.current_limit_a = 40;
  Design second = first;
  second.rear_wheel_diameter_in = first.rear_wheel_diameter_in + 0.5;
  Design third = first;
  third.current_limit_a = 20;
  SweepResult result;
  result.candidates = {ranked(1, first), ranked(2, second), ranked(3, third)};
  PlotPlan plan;
  add_match_temperature_plot(study, result, plan);
  ASSERT_EQ(plan.data["plots"].size(), 1u);
  const json& series = plan.data["plots"][0]["series"];
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0]["label"], peak_label("#1, #2", first));
  EXPECT_TRUE(series[0].value("highlight", false));
  EXPECT_EQ(series[1]["label"], peak_label("#3", third));
  EXPECT_FALSE(series[1].value("highlight", false));
  EXPECT_NE(series[0]["winding"], series[1]["winding"]);
}

}  // namespace
}  // namespace drivesweep
