// Tests of the match model's metrics where every metric goes (metrics_match.hpp): compute_metrics
// and the batch give them when the study asks, the push currents are the physical model's at rest
// (written out again in support/physical_by_hand), the match's are its run's (the pack's share
// divided here by hand), a study that asks for none pays and lists none, and a limit on a match
// that is unreachable counts the design unreachable.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"
#include "support/physical_by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::study_from;

// A physical robot with the thermal network, a winding limit, a pack's capacity and a footprint,
// over two current limits, and a match of every segment kind.
std::string match_study(const std::string& cycle, const std::string& limits = "") {
  return R"({"model": "physical",
    "parameters": {"motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8,
      "battery_resistance_ohm": 0.015, "current_limit_a": [40, 80],
      "motor_winding_to_case_k_per_w": 0.5, "motor_case_to_ambient_k_per_w": 4,
      "motor_heat_capacity_j_per_k": 20, "motor_case_heat_capacity_j_per_k": 90,
      "motor_max_winding_temperature_c": 120, "battery_capacity_mah": 1300,
      "wheelbase_in": 8, "track_width_in": 12},
    "match": {"duration_s": 60, "cycle": )" +
         cycle + R"(},
    "constraints": {"limits": [)" +
         limits + R"(]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})";
}
constexpr const char* kEveryKind =
    R"([{"sprint_ft": 16}, {"push_s": 3}, {"turn_deg": 180}, {"rest_s": 2}])";

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(MatchMetrics, ThePushIsThePhysicalModelAtRestUnderIdealTractionControl) {
  const Study s = study_from(match_study(kEveryKind));
  const Grid grid(s);
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design d = grid.design_at(i);
    const Metrics m = compute_metrics(d, s.simulation, s.distance_m);
    const test::PhysicalByHand by_hand(d);
    EXPECT_LT(test::relative_error(m[Metric::push_phase_current_a], by_hand.phase_current(0.0)),
              1e-12);
    EXPECT_LT(test::relative_error(m[Metric::push_battery_current_a],
                                   by_hand.motors * by_hand.esc_current(0.0)),
              1e-12);
  }
}

TEST(MatchMetrics, TheMatchsMetricsAreItsRunsAndThePacksShareIsItsChargeOverQ) {
  const Study s = study_from(match_study(kEveryKind));
  const Design d = Grid(s).design_at(1);
  const Metrics m = compute_metrics(d, s.simulation, s.distance_m);
  const MatchOutcome o = run_match(d, s.simulation, *s.simulation.match);
  ASSERT_TRUE(o.reachable);
  EXPECT_TRUE(same_bits(m[Metric::match_peak_winding_temperature_c], o.peak_winding_c));
  EXPECT_TRUE(same_bits(m[Metric::match_end_winding_temperature_c], o.end_winding_c));
  EXPECT_TRUE(same_bits(m[Metric::match_end_case_temperature_c], o.end_case_c));
  EXPECT_TRUE(same_bits(m[Metric::match_charge_mah], o.charge_mah));
  EXPECT_TRUE(same_bits(m[Metric::match_energy_j], o.energy_j));
  EXPECT_EQ(m[Metric::match_sprints], o.sprints);
  EXPECT_TRUE(same_bits(m[Metric::match_last_sprint_time_s], o.last_sprint_time_s));
  EXPECT_LT(test::relative_error(m[Metric::match_battery_used_fraction], o.charge_mah / 1300.0),
            1e-15);
  // A winding limit the match never reaches is a time that never comes: +infinity, not NaN.
  if (std::isnan(o.winding_limit_time_s)) {
    EXPECT_EQ(m[Metric::match_winding_limit_time_s], std::numeric_limits<double>::infinity());
  } else {
    EXPECT_TRUE(same_bits(m[Metric::match_winding_limit_time_s], o.winding_limit_time_s));
  }
  const PushTurnMetrics p = compute_push_turn_metrics(d, s.simulation);
  EXPECT_TRUE(same_bits(m[Metric::turn_force_ratio], p.turn_force_ratio));
  EXPECT_TRUE(same_bits(m[Metric::pivot_turn_rate_deg_per_s], p.pivot_turn_rate_deg_per_s));
  EXPECT_TRUE(same_bits(m[Metric::pivot_180_time_s], p.pivot_180_time_s));
}

TEST(MatchMetrics, WithoutBeingAskedForTheyAreNaNAndTheRestIsUnchanged) {
  const Study s = study_from(match_study(kEveryKind));
  const Design d = Grid(s).design_at(0);
  SimulationSettings plain = s.simulation;
  plain.match_model_metrics = false;
  const Metrics with = compute_metrics(d, s.simulation, s.distance_m);
  const Metrics without = compute_metrics(d, plain, s.distance_m);
  for (std::size_t i = 0; i < kMetricCount; ++i) {
    const auto metric = static_cast<Metric>(i);
    if (is_match_model_metric(metric)) {
      EXPECT_TRUE(std::isnan(without[metric])) << to_string(metric);
      EXPECT_FALSE(std::isnan(with[metric])) << to_string(metric);
    } else {
      EXPECT_TRUE(same_bits(with[metric], without[metric]) ||
                  (std::isnan(with[metric]) && std::isnan(without[metric])))
          << to_string(metric);
    }
  }
}

TEST(MatchMetrics, TheBatchGivesTheSameBitsAsOneDesignAtATime) {
  const Study s = study_from(match_study(kEveryKind));
  const Grid grid(s);
  std::vector<Design> designs;
  for (int copy = 0; copy < 4; ++copy) {
    for (std::uint64_t i = 0; i < grid.size(); ++i) designs.push_back(grid.design_at(i));
  }
  designs[3].motors_per_side = 2;
  designs[5].motor_case_to_ambient_k_per_w = 8;
  std::array<Metrics, kBatchLanes> batch;
  compute_metrics_batch(designs, s.simulation, s.distance_m, batch);
  for (std::size_t l = 0; l < designs.size(); ++l) {
    const Metrics one = compute_metrics(designs[l], s.simulation, s.distance_m);
    for (std::size_t i = 0; i < kMetricCount; ++i) {
      EXPECT_EQ(std::memcmp(&one.values[i], &batch[l].values[i], sizeof(double)), 0)
          << "lane " << l << " " << to_string(static_cast<Metric>(i));
    }
  }
}

TEST(MatchMetrics, ALimitOnAMatchThatIsUnreachableCountsTheDesignUnreachable) {
  // A 1000 ft sprint is not covered within the 5 s simulated: no match metric can be computed.
  const Study s = study_from(match_study(R"([{"sprint_ft": 1000}, {"rest_s": 2}])",
                                         R"({"metric": "match_peak_winding_temperature_c",
                                             "max": 120})"));
  const Evaluator evaluator(s);
  const Evaluation e = evaluator.evaluate(Grid(s).design_at(0));
  EXPECT_TRUE(std::isnan(e.metrics[Metric::match_peak_winding_temperature_c]));
  EXPECT_TRUE(std::isnan(e.metrics[Metric::match_charge_mah]));
  EXPECT_EQ(e.verdict, Verdict::unreachable);
  // Another limit the design fails rejects it, before or after the one on the unreachable match
  // (which has nothing to judge).
  const auto judged_with = [](const std::string& limits) {
    const Study unreachable =
        study_from(match_study(R"([{"sprint_ft": 1000}, {"rest_s": 2}])", limits));
    return Evaluator(unreachable).evaluate(Grid(unreachable).design_at(0));
  };
  const Evaluation before = judged_with(R"({"metric": "top_speed_mph", "min": 1000},
                                           {"metric": "match_sprints", "min": 1})");
  EXPECT_EQ(before.verdict, Verdict::limits);
  EXPECT_EQ(before.limit, 0u);
  const Evaluation after = judged_with(R"({"metric": "match_sprints", "min": 1},
                                          {"metric": "top_speed_mph", "min": 1000})");
  EXPECT_EQ(after.verdict, Verdict::limits);
  EXPECT_EQ(after.limit, 1u);
  // Reachable, the same limit holds or fails on its value.
  const Study reachable = study_from(match_study(kEveryKind, R"({"metric": "match_sprints",
                                                                "min": 1000})"));
  const Evaluation r = Evaluator(reachable).evaluate(Grid(reachable).design_at(0));
  EXPECT_EQ(r.verdict, Verdict::limits);
}

TEST(MatchMetrics, ResultFilesListThemOnlyWhereTheStudyAsksAndGivesTheirInputs) {
  const Study physical = load_study_file(test::study_path("physical-sweep.json"));
  for (Metric m : result_metrics(physical)) EXPECT_FALSE(is_match_model_metric(m)) << to_string(m);
  const Study s = study_from(match_study(kEveryKind));
  std::size_t listed = 0;
  for (Metric m : result_metrics(s)) listed += is_match_model_metric(m) ? 1u : 0u;
  EXPECT_EQ(listed, kMetricCount - kFirstMatchModelMetric);
  // Without the pack's capacity its share is not listed; without the footprint, no turn metric.
  std::string no_pack = match_study(R"([{"sprint_ft": 16}, {"push_s": 3}])");
  auto replace = [&](const std::string& what, const std::string& with) {
    no_pack.replace(no_pack.find(what), what.size(), with);
  };
  replace(R"("battery_capacity_mah": 1300,)", "");
  replace(R"("wheelbase_in": 8, "track_width_in": 12)", R"("ambient_temperature_c": 25)");
  const Study without = study_from(no_pack);
  for (Metric m : result_metrics(without)) {
    EXPECT_NE(m, Metric::match_battery_used_fraction);
    EXPECT_NE(m, Metric::pivot_180_time_s);
    EXPECT_NE(m, Metric::turn_force_ratio);
  }
}

}  // namespace
}  // namespace drivesweep
