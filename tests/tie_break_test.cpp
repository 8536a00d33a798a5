// The objective's "then": a tie on the objective goes to the "then" metric, a tie on both to grid
// order. The expected order is a brute force written here: every design of the grid in turn
// through the plain one-design model (compute_metrics), sorted by the objective and the "then"
// metric each rounded to 40 significant bits (test::rounded_to_40_bits, evaluator.hpp's rule),
// then by grid index. The designs tie on the objective at the traction bound (physical-sweep's
// tie, on a smaller grid).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/tie_report.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/study/study_description.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// 78400 raw designs of physical-sweep's question; the fastest reach 16 ft at the traction bound
// whatever their current limit, pack or motor count, and differ in the charge they draw.
constexpr const char* kParameters = R"(
    "gearbox_reduction": [19],
    "front_motor_pulley_teeth": 30,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 21, "step": 1},
    "rear_pulley_teeth": {"from": 18, "to": 27, "step": 1},
    "front_wheel_diameter_in": {"from": 2, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 2.5, "to": 4, "step": 0.25},
    "current_limit_a": {"from": 40, "to": 100, "step": 20},
    "motor_resistance_ohm": 0.035,
    "motor_no_load_current_a": 1.8,
    "battery_resistance_ohm": [0.015, 0.040],
    "motors_per_side": [1, 2])";

// `then` is what goes after the objective's distance ("" for none); `extra` more top-level keys.
Study tie_study(const std::string& then, const std::string& extra = "", int top = 40) {
  return test::study_from(R"({"name": "ties", "model": "physical", "parameters": {)" +
                          std::string(kParameters) + R"(}, "simulation": {)" +
                          std::string(test::kExact5s) + R"(}, "constraints": {)" +
                          std::string(test::kShearForceConstraints) + R"(}, "objective": {)" +
                          std::string(test::kFastestTo16Ft) + then + "}, " + extra +
                          R"("output": {"top": )" + std::to_string(top) + "}}");
}

struct BruteRanked {
  double objective_key, then_key;
  std::uint64_t index;
  friend bool operator<(const BruteRanked& a, const BruteRanked& b) {
    return std::tie(a.objective_key, a.then_key, a.index) <
           std::tie(b.objective_key, b.then_key, b.index);
  }
};

// Every feasible design ranked by time_to_distance_s, then `then` (negated when maximised), then
// grid order.
std::vector<BruteRanked> brute_ranking(const Study& study, Metric then, bool maximize_then) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  std::vector<BruteRanked> ranked;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    Design d;
    grid.design_at(i, d);
    if (evaluator.geometric_verdict(d) != Verdict::feasible) continue;
    const Metrics m = compute_metrics(d, study.simulation, study.distance_m);
    const double t = m[Metric::time_to_distance_s];
    if (!evaluator.meets_limits(m) || !std::isfinite(t)) continue;
    const double x = maximize_then ? -m[then] : m[then];
    ranked.push_back({test::rounded_to_40_bits(t), test::rounded_to_40_bits(x), i});
  }
  std::sort(ranked.begin(), ranked.end());
  return ranked;
}

// Whether the designs that tie with the first on the objective differ in the "then" metric.
bool then_tells_the_tie_apart(const std::vector<BruteRanked>& ranked) {
  return std::any_of(ranked.begin(), ranked.end(), [&](const BruteRanked& r) {
    return r.objective_key == ranked.front().objective_key && r.then_key != ranked.front().then_key;
  });
}

std::uint64_t tied_with_first(const std::vector<BruteRanked>& ranked) {
  return static_cast<std::uint64_t>(std::count_if(ranked.begin(), ranked.end(), [&](const auto& r) {
    return r.objective_key == ranked.front().objective_key;
  }));
}

void expect_order(const SweepResult& got, const std::vector<BruteRanked>& want, std::size_t top) {
  ASSERT_EQ(got.candidates.size(), std::min(top, want.size()));
  for (std::size_t k = 0; k < got.candidates.size(); ++k) {
    EXPECT_EQ(got.candidates[k].grid_index, want[k].index) << "rank " << k + 1;
  }
}

TEST(TieBreak, ThenMetricOrdersTheDesignsThatTieOnTheObjective) {
  const Study study = tie_study(R"(, "then": {"minimize": "sprint_charge_mah"})");
  const std::vector<BruteRanked> want = brute_ranking(study, Metric::sprint_charge_mah, false);
  // The question has a tie to break: many designs tie with the first, and the charge tells
  // some of them apart.
  ASSERT_GT(tied_with_first(want), 20u);
  ASSERT_TRUE(then_tells_the_tie_apart(want));
  for (const bool prune : {true, false}) {
    for (const unsigned jobs : {1u, 2u}) {
      SCOPED_TRACE(testing::Message() << "prune " << prune << ", jobs " << jobs);
      const SweepResult got = test::sweep(study, prune, jobs);
      expect_order(got, want, 40);
      ASSERT_TRUE(got.tied_with_best.has_value());
      EXPECT_EQ(*got.tied_with_best, tied_with_first(want));
    }
  }
}

TEST(TieBreak, ThenMayMaximise) {
  const Study study = tie_study(R"(, "then": {"maximize": "sprint_charge_mah"})");
  const std::vector<BruteRanked> want = brute_ranking(study, Metric::sprint_charge_mah, true);
  ASSERT_TRUE(then_tells_the_tie_apart(want));
  expect_order(test::sweep(study, true, 2), want, 40);
  expect_order(test::sweep(study, false, 1), want, 40);
}

// Without "then" the default secondary objective (the smaller wheel-speed mismatch) ranks the
// tie as before; the charge-first order is another one.
TEST(TieBreak, WithoutThenTheWheelSpeedMismatchBreaksTheTie) {
  const Study study = tie_study("");
  const std::vector<BruteRanked> want =
      brute_ranking(study, Metric::wheel_speed_mismatch_percent, false);
  const SweepResult got = test::sweep(study, true, 2);
  // The mismatch compared to 1e-9 %, not to 40 bits: equal here where both are 0 or far apart.
  std::vector<std::uint64_t> by_mismatch, by_charge;
  for (const Candidate& c : got.candidates) by_mismatch.push_back(c.grid_index);
  const SweepResult charged =
      test::sweep(tie_study(R"(, "then": {"minimize": "sprint_charge_mah"})"), true, 2);
  for (const Candidate& c : charged.candidates) by_charge.push_back(c.grid_index);
  EXPECT_NE(by_mismatch, by_charge);
  ASSERT_FALSE(got.candidates.empty());
  EXPECT_EQ(
      test::rounded_to_40_bits(got.candidates.front().metrics[Metric::time_to_distance_s]),
      test::rounded_to_40_bits(charged.candidates.front().metrics[Metric::time_to_distance_s]));
  EXPECT_LE(charged.candidates.front().metrics[Metric::sprint_charge_mah],
            got.candidates.front().metrics[Metric::sprint_charge_mah]);
}

// The baseline's rank counts the designs ahead of it by the same order: those of a faster time,
// and of the same time and less charge, and of both the same and a smaller grid index.
TEST(TieBreak, BaselineRankFollowsTheThenMetric) {
  const std::string baseline = R"("baseline": {"front_pulley_teeth": 18, "rear_pulley_teeth": 24,
      "front_wheel_diameter_in": 3, "rear_wheel_diameter_in": 4, "current_limit_a": 80,
      "battery_resistance_ohm": 0.015, "motors_per_side": 2}, )";
  const Study study = tie_study(R"(, "then": {"minimize": "sprint_charge_mah"})", baseline);
  const std::vector<BruteRanked> want = brute_ranking(study, Metric::sprint_charge_mah, false);
  const Grid grid(study);
  const auto index = grid.index_of(study.baseline->design);
  ASSERT_TRUE(index.has_value());
  const auto at = std::find_if(want.begin(), want.end(),
                               [&](const BruteRanked& r) { return r.index == *index; });
  ASSERT_NE(at, want.end()) << "the baseline is feasible";
  ASSERT_EQ(at->objective_key, want.front().objective_key) << "and ties the best";
  for (const bool prune : {true, false}) {
    const SweepResult got = test::sweep(study, prune, 2);
    ASSERT_TRUE(got.baseline && got.baseline->ahead);
    EXPECT_EQ(*got.baseline->ahead, static_cast<std::uint64_t>(at - want.begin()));
  }
}

// The tie is said: how many designs tie with #1, and what put #1 first.
TEST(TieBreak, TheTieIsSaidWithItsCountAndWhatBrokeIt) {
  const Study study = tie_study(R"(, "then": {"minimize": "sprint_charge_mah"})");
  const std::vector<BruteRanked> want = brute_ranking(study, Metric::sprint_charge_mah, false);
  const SweepResult got = test::sweep(study, true, 1);
  const std::string tie = tie_sentence(study, got);
  EXPECT_TRUE(tie.starts_with(std::to_string(tied_with_first(want)) +
                              " designs tie with #1 on time_to_distance_s ("))
      << tie;
  EXPECT_TRUE(tie.ends_with(want[0].then_key == want[1].then_key
                                ? "#1 and #2 tie on sprint_charge_mah (the study's \"then\") too, "
                                  "so grid order put #1 first"
                                : "the smaller sprint_charge_mah (the study's \"then\") put #1 "
                                  "first"))
      << tie;
  const std::string report = report_markdown(study, got, make_design_review(study, got), {});
  EXPECT_NE(report.find("\n**Ties**: " + tie + ".\n"), std::string::npos) << report;
  EXPECT_NE(report.find("; a tie on the objective goes to the smaller sprint_charge_mah (the "
                        "study's \"then\"), then grid order. "),
            std::string::npos);
  EXPECT_NE(report.find("- Objective: minimize time_to_distance_s over 16 ft (4.8768 m); on a "
                        "tie, minimize sprint_charge_mah\n"),
            std::string::npos);
  const std::string json = results_json(study, got, make_design_review(study, got));
  EXPECT_NE(json.find(R"("then": {
    "minimize": "sprint_charge_mah"
  })"),
            std::string::npos)
      << json.substr(0, 400);
}

// Without "then", the sentence names the default tie-break; designs that tie on it too go to
// grid order, and the sentence says so.
TEST(TieBreak, TheDefaultTieBreakIsNamedAndGridOrderWhereItTiesToo) {
  const Study study = tie_study("");
  const SweepResult got = test::sweep(study, true, 1);
  ASSERT_GT(got.candidates.size(), 1u);
  const Candidate& a = got.candidates[0];
  const Candidate& b = got.candidates[1];
  ASSERT_EQ(test::rounded_to_40_bits(a.metrics[Metric::time_to_distance_s]),
            test::rounded_to_40_bits(b.metrics[Metric::time_to_distance_s]));
  const bool both_tie = std::nearbyint(a.metrics[Metric::wheel_speed_mismatch_percent] / 1e-9) ==
                        std::nearbyint(b.metrics[Metric::wheel_speed_mismatch_percent] / 1e-9);
  const std::string tie = tie_sentence(study, got);
  EXPECT_TRUE(tie.ends_with(
      both_tie ? "#1 and #2 tie on wheel_speed_mismatch_percent (the default tie-break: the study "
                 "names no \"then\") too, so grid order put #1 first"
               : "the smaller wheel_speed_mismatch_percent (the default tie-break: the study "
                 "names no \"then\") put #1 first"))
      << tie;
}

}  // namespace
}  // namespace drivesweep
