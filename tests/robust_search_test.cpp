// The NLopt search of an uncertain study against the brute force (support/robust_brute_force:
// every design, every scenario, each through the plain one-design model): its best design is
// the grid's best robust design, to the grid's resolution or better, and the statistic it
// reports for it is the brute force's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drivesweep/search/search.hpp"
#include "drivesweep/study/study.hpp"
#include "support/robust_brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::BruteResult;
using test::robust_brute_force;

SearchResult search(const Study& study) {
  SearchRunOptions options;
  options.top = 1000;
  return run_search(study, options);
}

// 120 raw designs, all discrete: level wheel pairs, matched pulleys, three current limits.
constexpr const char* kDiscrete = R"(
    "gearbox_reduction": [11, 15, 19, 23, 27],
    "front_motor_pulley_teeth": [14, 18],
    "rear_motor_pulley_teeth": [14, 18],
    "front_wheel_diameter_in": [2.5, 3],
    "rear_wheel_diameter_in": [3, 3.5],
    "current_limit_a": [30, 40, 70])";
constexpr const char* kGeometry = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5})";
constexpr const char* kMuEta = R"({"parameters": {
    "friction_coefficient": [0.7, 0.9, 1.1], "drivetrain_efficiency": [0.7, 0.9]}})";
constexpr const char* kShortRun = R"("method": "exact", "time_step_s": 0.02, "total_time_s": 1.6)";

std::string study_text(const std::string& parameters, const std::string& limits,
                       const std::string& objective, const std::string& uncertainty,
                       const std::string& method, const std::string& model = "") {
  return R"({"name": "robust-search", )" + (model.empty() ? "" : R"("model": ")" + model + "\", ") +
         R"("parameters": {)" + parameters + R"(}, "constraints": {)" + kGeometry + limits +
         R"(}, "objective": {)" + objective + R"(}, "simulation": {)" + kShortRun +
         R"(}, "search": {"method": ")" + method + R"("}, "output": {"top": 1000})" +
         (uncertainty.empty() ? "" : R"(, "uncertainty": )" + uncertainty) + "}";
}

// A discrete search is exact: the brute force's counts, and its ranking with every statistic
// and spread, bit for bit.
void expect_search_is_the_brute_force(const std::string& limits, const std::string& objective,
                                      const std::string& uncertainty,
                                      const std::string& model = "") {
  // The physical model's motor, as studies/physical-sweep.json assumes it.
  const std::string parameters =
      std::string(kDiscrete) +
      (model.empty() ? "" : R"(, "motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8)");
  const Study grid = test::study_from(
      study_text(parameters, limits, objective, uncertainty, "grid", model), "grid.json");
  const Study nlopt = test::study_from(
      study_text(parameters, limits, objective, uncertainty, "nlopt", model), "nlopt.json");
  const BruteResult want = robust_brute_force(grid);
  ASSERT_GT(want.counts.feasible, 3u);
  const SearchResult got = search(nlopt);
  EXPECT_EQ(got.sweep.counts.feasible, want.counts.feasible);
  for (std::size_t v = 1; v < kVerdictCount; ++v) {
    EXPECT_EQ(got.sweep.counts.by_verdict[v], want.counts.by_verdict[v])
        << to_string(static_cast<Verdict>(v));
  }
  EXPECT_EQ(got.sweep.counts.by_limit, want.counts.by_limit);
  ASSERT_EQ(got.sweep.candidates.size(), want.ranked.size());
  for (std::size_t k = 0; k < want.ranked.size(); ++k) {
    SCOPED_TRACE("rank " + std::to_string(k + 1));
    const Candidate& c = got.sweep.candidates[k];
    EXPECT_EQ(c.grid_index, want.ranked[k].index);
    ASSERT_TRUE(c.robust.has_value());
    EXPECT_EQ(c.robust->statistic, want.ranked[k].spread.statistic);
    EXPECT_EQ(c.robust->p90, want.ranked[k].spread.p90);
    EXPECT_EQ(c.robust->share_meeting, want.ranked[k].spread.share_meeting);
  }
  // The relaxation's optimum is a bound: no worse than the best buildable design.
  ASSERT_TRUE(got.optimizer.relaxed_optimum.has_value());
  EXPECT_LE(got.optimizer.relaxed_optimum->objective, want.ranked.front().statistic);
}

constexpr const char* kTraction = R"(, "limits": [{"metric": "traction_ratio", "min": 1.0}])";

// The worst of six scenarios, the traction limit in every one.
TEST(RobustSearch, WorstCaseIsTheBruteForce) {
  expect_search_is_the_brute_force(
      kTraction, R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "worst")",
      kMuEta);
}

// A percentile of random draws, the traction limit in 60 % of them.
TEST(RobustSearch, PercentileWithAProbabilityLimitIsTheBruteForce) {
  expect_search_is_the_brute_force(
      R"(, "limits": [{"metric": "traction_ratio", "min": 1.0, "probability": 0.6}])",
      R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p55")",
      R"({"parameters": {
      "friction_coefficient": {"distribution": "normal", "mean": 0.9, "sd": 0.15},
      "total_weight_lb": [28, 30, 32]}, "samples": 5, "seed": 11, "sampling": "random"})");
}

// The physical model (its ESC, battery and motor resistance), a top speed's mean.
TEST(RobustSearch, PhysicalModelIsTheBruteForce) {
  expect_search_is_the_brute_force(kTraction, R"("maximize": "top_speed_mph", "statistic": "mean")",
                                   R"({"parameters": {
      "friction_coefficient": [0.8, 1.0], "battery_resistance_ohm": [0.015, 0.04]}})",
                                   "physical");
}

// The current limit continuous, capped by a traction ratio of at most 2.5 in half the scenarios
// (the median time improves with the current up to where the cap binds, near 88.6 A):
// NLopt's design is judged by the brute force alone (a study of that one design, its values
// written with 17 digits), and beats the grid's best over 30..100 A in steps of 2.5 A.
TEST(RobustSearch, ContinuousCurrentBeatsTheGridsBest) {
  const std::string others = R"(
    "gearbox_reduction": [15, 19, 23], "front_motor_pulley_teeth": 14,
    "rear_motor_pulley_teeth": 14, "front_pulley_teeth": 12, "rear_pulley_teeth": 16,
    "front_wheel_diameter_in": 3, "rear_wheel_diameter_in": 4,
    "current_limit_a": )";
  const std::string limits = R"(, "limits": [{"metric": "traction_ratio", "min": 1.0},
      {"metric": "traction_ratio", "max": 2.5, "probability": 0.5}])";
  const std::string objective =
      R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p50")";
  const Study nlopt = test::study_from(
      study_text(others + R"({"from": 30, "to": 100})", limits, objective, kMuEta, "nlopt"));
  const Study grid = test::study_from(study_text(others + R"({"from": 30, "to": 100, "step": 2.5})",
                                                 limits, objective, kMuEta, "grid"));
  const BruteResult on_grid = robust_brute_force(grid);
  ASSERT_FALSE(on_grid.ranked.empty());
  const double grid_best = on_grid.ranked.front().statistic;

  const SearchResult got = search(nlopt);
  ASSERT_FALSE(got.sweep.candidates.empty());
  const Candidate& best = got.sweep.candidates.front();
  ASSERT_TRUE(best.robust.has_value());
  // The grid's points are points of the search's space, and the optimum lies between two of
  // them (87.5 A is the grid's best): the search does strictly better, no tolerance needed.
  EXPECT_LT(best.robust->statistic, grid_best);
  EXPECT_GT(best.design.current_limit_a, 87.5);
  EXPECT_LT(best.design.current_limit_a, 90.0);

  char current[32];
  std::snprintf(current, sizeof current, "%.17g", best.design.current_limit_a);
  char gear[32];
  std::snprintf(gear, sizeof gear, "%.17g", best.design.gearbox_reduction);
  std::string one = others + current;  // the gearbox's list replaced by NLopt's choice
  one.replace(one.find("[15, 19, 23]"), 12, gear);
  const BruteResult alone =
      robust_brute_force(test::study_from(study_text(one, limits, objective, kMuEta, "grid")));
  ASSERT_EQ(alone.ranked.size(), 1u);
  EXPECT_EQ(best.robust->statistic, alone.ranked.front().statistic);
}

// One scenario at the nominal values: the plain search's results, bit for bit, on a discrete
// and on a mixed study.
TEST(RobustSearch, OneNominalScenarioGivesThePlainSearch) {
  const std::string objective = R"("minimize": "time_to_distance_s", "distance_ft": 16)";
  const std::string mixed = R"(
    "gearbox_reduction": [15, 19, 23], "front_motor_pulley_teeth": 14,
    "rear_motor_pulley_teeth": 14, "front_pulley_teeth": 12, "rear_pulley_teeth": 16, "front_wheel_diameter_in": 3, "rear_wheel_diameter_in": 4,
    "current_limit_a": {"from": 30, "to": 100})";
  for (const std::string& parameters : {std::string(kDiscrete), mixed}) {
    const SearchResult want =
        search(test::study_from(study_text(parameters, kTraction, objective, "", "nlopt")));
    ASSERT_GT(want.sweep.counts.feasible, 0u);
    const SearchResult got = search(
        test::study_from(study_text(parameters, kTraction, objective + R"(, "statistic": "worst")",
                                    R"({"parameters": {"friction_coefficient": [1]}})", "nlopt")));
    EXPECT_EQ(got.sweep.counts.feasible, want.sweep.counts.feasible);
    EXPECT_EQ(got.sweep.counts.by_verdict, want.sweep.counts.by_verdict);
    EXPECT_EQ(got.optimizer.budget_spent, want.optimizer.budget_spent);
    ASSERT_EQ(got.sweep.candidates.size(), want.sweep.candidates.size());
    for (std::size_t k = 0; k < want.sweep.candidates.size(); ++k) {
      const Candidate& g = got.sweep.candidates[k];
      const Candidate& w = want.sweep.candidates[k];
      EXPECT_EQ(g.grid_index, w.grid_index);
      EXPECT_EQ(g.design.current_limit_a, w.design.current_limit_a);
      for (std::size_t i = 0; i < kMetricCount; ++i) {  // NaN where a metric is not computed
        EXPECT_TRUE(std::isnan(w.metrics.values[i]) ? std::isnan(g.metrics.values[i])
                                                    : g.metrics.values[i] == w.metrics.values[i])
            << to_string(static_cast<Metric>(i));
      }
      ASSERT_TRUE(g.robust.has_value());
      EXPECT_EQ(g.robust->statistic, w.metrics[Metric::time_to_distance_s]);
    }
    ASSERT_EQ(got.optimizer.relaxed_optimum.has_value(),
              want.optimizer.relaxed_optimum.has_value());
    if (want.optimizer.relaxed_optimum) {
      EXPECT_EQ(got.optimizer.relaxed_optimum->objective,
                want.optimizer.relaxed_optimum->objective);
      EXPECT_EQ(got.optimizer.relaxed_optimum->design.current_limit_a,
                want.optimizer.relaxed_optimum->design.current_limit_a);
    }
  }
}

}  // namespace
}  // namespace drivesweep
