// The grid sweep of an uncertain study against a brute force written here: every design of the
// grid in turn, every scenario in turn, each through the plain one-design model
// (compute_metrics), the statistics and verdicts computed from their definitions
// (docs/robust-design.md; robust_judge.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/baseline_report.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/study/uncertainty.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/robust_brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::BruteDesign;
using test::BruteResult;
using test::nearest_rank;
using test::robust_brute_force;

// 360 raw designs: two level wheel pairs of six, two matched pulley pairs of four; at 30 A some
// break traction at one friction and not at another.
constexpr const char* kParameters = R"(
    "gearbox_reduction": [11, 15, 19, 23, 27],
    "front_motor_pulley_teeth": [14, 18],
    "rear_motor_pulley_teeth": [14, 18],
    "front_wheel_diameter_in": [2.5, 3],
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [30, 40, 70])";

constexpr const char* kGeometry = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5})";

Study robust_study(const std::string& constraints, const std::string& objective,
                   const std::string& uncertainty, const std::string& simulation = "") {
  return test::study_from(R"({"name": "robust", "parameters": {)" + std::string(kParameters) +
                          R"(}, "constraints": {)" + std::string(kGeometry) + constraints +
                          R"(}, "objective": {)" + objective + "}, " +
                          (simulation.empty() ? "" : R"("simulation": {)" + simulation + "}, ") +
                          R"("output": {"top": 1000}, "uncertainty": )" + uncertainty + "}");
}

void expect_same_counts(const Counts& got, const Counts& want) {
  EXPECT_EQ(got.total, want.total);
  EXPECT_EQ(got.feasible, want.feasible);
  for (std::size_t v = 1; v < kVerdictCount; ++v) {
    EXPECT_EQ(got.by_verdict[v], want.by_verdict[v]) << to_string(static_cast<Verdict>(v));
  }
  EXPECT_EQ(got.by_limit, want.by_limit);
}

void expect_matches_brute_force(const Study& study) {
  const BruteResult want = robust_brute_force(study);
  for (const auto& [jobs, prune] :
       {std::pair{1u, true}, std::pair{2u, true}, std::pair{1u, false}, std::pair{2u, false}}) {
    SCOPED_TRACE("jobs " + std::to_string(jobs) + (prune ? ", pruned" : ", --no-prune"));
    const SweepResult got = test::sweep(study, prune, jobs);
    expect_same_counts(got.counts, want.counts);
    ASSERT_EQ(got.candidates.size(), want.ranked.size());
    for (std::size_t k = 0; k < want.ranked.size(); ++k) {
      SCOPED_TRACE("rank " + std::to_string(k + 1));
      const Candidate& c = got.candidates[k];
      const BruteDesign& b = want.ranked[k];
      EXPECT_EQ(c.grid_index, b.index);
      ASSERT_TRUE(c.robust.has_value());
      EXPECT_EQ(c.robust->statistic, b.spread.statistic);
      EXPECT_EQ(c.robust->min, b.spread.min);
      EXPECT_EQ(c.robust->mean, b.spread.mean);
      EXPECT_EQ(c.robust->p10, b.spread.p10);
      EXPECT_EQ(c.robust->p90, b.spread.p90);
      EXPECT_EQ(c.robust->max, b.spread.max);
      EXPECT_EQ(c.robust->share_meeting, b.spread.share_meeting);
    }
  }
}

constexpr const char* kTraction = R"(,
    "limits": [{"metric": "traction_ratio", "min": 1.0}])";
constexpr const char* kMuEtaGrid = R"({"parameters": {
    "friction_coefficient": [0.7, 0.9, 1.1], "drivetrain_efficiency": [0.7, 0.8, 0.9]}})";

constexpr const char* kShortRun = R"("method": "exact", "time_step_s": 0.02, "total_time_s": 1.6)";

// The worst of nine scenarios; the traction limit in every one of them, which rejects designs
// that the nominal friction would pass; a design that does not reach the distance within the
// simulated time in one of them is unreachable.
TEST(RobustSweep, WorstCaseMatchesTheBruteForce) {
  const Study study =
      robust_study(kTraction, R"("minimize": "time_to_distance_s", "distance_ft": 16,
                   "statistic": "worst")",
                   kMuEtaGrid, kShortRun);
  const BruteResult want = robust_brute_force(study);
  ASSERT_GT(want.counts.feasible, 3u);
  ASSERT_GT(want.counts.by_limit[0], 0u);
  ASSERT_GT(want.counts.rejected(Verdict::unreachable), 0u);
  expect_matches_brute_force(study);
}

// The mean over 16 Sobol draws of two distributions, a top speed maximised.
TEST(RobustSweep, MeanOfSobolDrawsMatchesTheBruteForce) {
  const Study study = robust_study(kTraction, R"("maximize": "top_speed_mph", "statistic": "mean")",
                                   R"({"parameters": {
      "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1},
      "drivetrain_efficiency": {"distribution": "triangular", "from": 0.7, "mode": 0.8,
                                "to": 0.9}}, "samples": 16, "seed": 3})");
  ASSERT_GT(robust_brute_force(study).counts.feasible, 3u);
  expect_matches_brute_force(study);
}

// The objective's "then" across the scenarios: the traction-limited designs tie on their
// pushing force, and the tie goes to the same statistic (p80, then the worst) of the time to
// 16 ft, which the brute force computes from every scenario's time.
TEST(RobustSweep, ThenBreaksTiesByTheSameStatisticAcrossTheScenarios) {
  for (const char* statistic : {"p80", "worst", "mean"}) {
    SCOPED_TRACE(statistic);
    const Study study = robust_study(
        kTraction,
        R"("maximize": "pushing_force_robot_n", "distance_ft": 16, "statistic": ")" +
            std::string(statistic) + R"(", "then": {"minimize": "time_to_distance_s"})",
        R"({"parameters": {
        "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1},
        "drivetrain_efficiency": {"distribution": "uniform", "from": 0.7, "to": 0.9}},
        "samples": 16, "seed": 5})");
    const BruteResult want = robust_brute_force(study);
    ASSERT_GT(want.counts.feasible, 3u);
    // Some designs tie on the force and differ in their time: the "then" orders them.
    const Evaluator evaluator(study);
    bool tie_broken = false;
    for (std::size_t k = 1; k < want.ranked.size(); ++k) {
      tie_broken = tie_broken || (evaluator.objective_key(want.ranked[k].statistic) ==
                                      evaluator.objective_key(want.ranked[k - 1].statistic) &&
                                  want.ranked[k].secondary != want.ranked[k - 1].secondary);
    }
    EXPECT_TRUE(tie_broken);
    expect_matches_brute_force(study);
  }
}

// A percentile of a maximised pushing force counts from the strongest: p80 is the force met or
// beaten in 80 % of the 16 draws (the brute force sorts from the largest), as "worst" is p100.
TEST(RobustSweep, PercentileOfAMaximisedMetricCountsFromTheBest) {
  const Study study =
      robust_study(kTraction, R"("maximize": "pushing_force_robot_n", "statistic": "p80")",
                   R"({"parameters": {
      "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1},
      "drivetrain_efficiency": {"distribution": "uniform", "from": 0.7, "to": 0.9}},
      "samples": 16, "seed": 5})");
  ASSERT_GT(robust_brute_force(study).counts.feasible, 3u);
  expect_matches_brute_force(study);
}

// A percentile of random draws, with a traction limit that needs to hold in 60 % of them, and a
// 1.5 s simulation in which some designs do not reach the distance in some scenarios: those
// count as the worst time there is, and as failing the limit, and a design may still pass.
TEST(RobustSweep, PercentileAndProbabilityLimitMatchTheBruteForce) {
  const Study study =
      robust_study(R"(, "limits": [{"metric": "traction_ratio", "min": 1.0, "probability": 0.6}])",
                   R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p55")",
                   R"({"parameters": {
      "friction_coefficient": {"distribution": "normal", "mean": 0.9, "sd": 0.15},
      "total_weight_lb": [28, 30, 32]}, "samples": 10, "seed": 11, "sampling": "random"})",
                   R"("method": "exact", "time_step_s": 0.02, "total_time_s": 1.5)");
  const BruteResult want = robust_brute_force(study);
  ASSERT_GT(want.counts.feasible, 3u);
  ASSERT_GT(want.counts.by_limit[0], 0u);
  ASSERT_TRUE(std::ranges::any_of(want.ranked, [](const BruteDesign& b) {
    return b.spread.max == std::numeric_limits<double>::infinity() && b.spread.share_meeting < 1;
  }));
  expect_matches_brute_force(study);
}

// Belts on both axles (the 18-tooth motor pulleys' rear belt is 0.029 in off): the pruned plan
// fits the front belt once per group and the rear one per design, before any scenario is run.
TEST(RobustSweep, BeltsAndP90MatchTheBruteForce) {
  const Study study = robust_study(R"(,
    "belts": {
      "front": {"pitch_mm": 5, "center_distance_in": 3.0, "lengths_teeth": "any",
                "tolerance_in": 0.05},
      "rear": {"pitch_mm": 5, "center_distance_in": 3.5, "lengths_teeth": "any",
               "tolerance_in": 0.02}},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])",
                                   R"("minimize": "time_to_distance_s", "distance_ft": 16,
                                      "statistic": "p90")",
                                   kMuEtaGrid);
  const BruteResult want = robust_brute_force(study);
  ASSERT_GT(want.counts.feasible, 3u);
  ASSERT_GT(want.counts.rejected(Verdict::belt), 0u);
  expect_matches_brute_force(study);
}

// A limit on a belt metric, which each scenario's metrics carry: the 18-tooth motor pulleys'
// rear belt (0.029 in off) passes the belts constraint's 0.05 in and fails the limit's 0.02 in.
TEST(RobustSweep, BeltMetricLimitMatchesTheBruteForce) {
  const Study study = robust_study(R"(,
    "belts": {
      "rear": {"pitch_mm": 5, "center_distance_in": 3.5, "lengths_teeth": "any",
               "tolerance_in": 0.05}},
    "limits": [{"metric": "traction_ratio", "min": 1.0},
               {"metric": "rear_belt_center_error_in", "min": -0.02, "max": 0.02}])",
                                   R"("minimize": "time_to_distance_s", "distance_ft": 16,
                                      "statistic": "worst")",
                                   kMuEtaGrid);
  const BruteResult want = robust_brute_force(study);
  ASSERT_GT(want.counts.feasible, 3u);
  ASSERT_GT(want.counts.by_limit[1], 0u);
  expect_matches_brute_force(study);
}

// Scenarios on both sides of the most a judge tables (2^12 values, here two per scenario):
// 2,048 scenarios are tabled, 2,049 drawn batch by batch; two designs each.
TEST(RobustSweep, TabledAndDrawnScenariosMatchTheBruteForce) {
  for (const char* samples : {"2048", "2049"}) {
    SCOPED_TRACE(samples);
    const Study study = test::study_from(
        R"({"name": "robust", "parameters": {"current_limit_a": [40, 70]},
            "objective": {"minimize": "time_to_distance_s", "distance_ft": 16,
                          "statistic": "p90"},
            "uncertainty": {"parameters": {
              "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1},
              "drivetrain_efficiency": {"distribution": "uniform", "from": 0.7, "to": 0.9}},
              "samples": )" +
        std::string(samples) + "}}");
    ASSERT_EQ(robust_brute_force(study).counts.feasible, 2u);
    expect_matches_brute_force(study);
  }
}

// The percentile's nearest rank, worked by hand: of 1..10, p10 is the first value, p15 the
// second (ceil(1.5) = 2), p90 the ninth, p100 the last.
TEST(RobustSweep, NearestRankPercentileByHand) {
  std::vector<double> v{7, 3, 10, 1, 9, 2, 8, 5, 4, 6};
  EXPECT_EQ(nearest_rank_percentile(v, 10), 1);
  EXPECT_EQ(nearest_rank_percentile(v, 15), 2);
  EXPECT_EQ(nearest_rank_percentile(v, 90), 9);
  EXPECT_EQ(nearest_rank_percentile(v, 100), 10);
  EXPECT_EQ(nearest_rank_percentile(v, 0.5), 1);
}

// Counted from the largest (a maximised metric's best end): p10 is the largest of 1..10, p15
// the second largest, p90 the second smallest, p100 the smallest.
TEST(RobustSweep, NearestRankPercentileFromTheLargestByHand) {
  std::vector<double> v{7, 3, 10, 1, 9, 2, 8, 5, 4, 6};
  EXPECT_EQ(nearest_rank_percentile(v, 10, true), 10);
  EXPECT_EQ(nearest_rank_percentile(v, 15, true), 9);
  EXPECT_EQ(nearest_rank_percentile(v, 90, true), 2);
  EXPECT_EQ(nearest_rank_percentile(v, 100, true), 1);
  EXPECT_EQ(nearest_rank_percentile(v, 0.5, true), 10);
}

// One scenario at the nominal values: the plain study's counts and ranking, whatever the
// statistic.
TEST(RobustSweep, OneNominalScenarioGivesThePlainStudy) {
  const std::string objective = R"("minimize": "time_to_distance_s", "distance_ft": 16)";
  const Study plain =
      test::study_from(R"({"name": "plain", "parameters": {)" + std::string(kParameters) +
                       R"(}, "constraints": {)" + kGeometry + kTraction + R"(}, "objective": {)" +
                       objective + R"(}, "output": {"top": 1000}})");
  const SweepResult want = test::sweep(plain, true, 1);
  ASSERT_GT(want.counts.feasible, 3u);
  for (const char* statistic : {"worst", "mean", "p50"}) {
    SCOPED_TRACE(statistic);
    const Study robust =
        robust_study(kTraction, objective + R"(, "statistic": ")" + statistic + "\"",
                     R"({"parameters": {"friction_coefficient": [1]}})");
    ASSERT_EQ(robust.base.friction_coefficient, 1.0);  // the nominal value
    const SweepResult got = test::sweep(robust, true, 2);
    expect_same_counts(got.counts, want.counts);
    ASSERT_EQ(got.candidates.size(), want.candidates.size());
    for (std::size_t k = 0; k < want.candidates.size(); ++k) {
      EXPECT_EQ(got.candidates[k].grid_index, want.candidates[k].grid_index) << k;
      EXPECT_EQ(got.candidates[k].robust->statistic,
                want.candidates[k].metrics[Metric::time_to_distance_s]);
    }
  }
}

// The nominal ranks, from a brute force of the study at its nominal values: the designs that
// pass there, ranked by the objective, the mismatch and grid order.
std::vector<std::uint64_t> nominal_ranking(const Study& study) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  std::vector<std::tuple<double, double, std::uint64_t>> keys;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    Design d;
    grid.design_at(i, d);
    if (evaluator.geometric_verdict(d) != Verdict::feasible) continue;
    const Metrics m = compute_metrics(d, study.simulation, study.distance_m);
    if (!evaluator.meets_limits(m) || !std::isfinite(m[study.objective->metric])) continue;
    keys.emplace_back(evaluator.objective_key(m[study.objective->metric]),
                      evaluator.secondary_key(m[Metric::wheel_speed_mismatch_percent]), i);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint64_t> order;
  for (const auto& k : keys) order.push_back(std::get<2>(k));
  return order;
}

// results.csv ends each row with the design's values across the scenarios and its nominal rank,
// as the brute force finds them; results.json carries them too. The scenarios' friction is below
// the nominal 1, so a 30 A design that breaks traction only at the nominal values ranks.
TEST(RobustSweep, ResultFilesCarryTheValuesAcrossTheScenarios) {
  const Study study =
      robust_study(kTraction, R"("minimize": "time_to_distance_s", "distance_ft": 16,
                   "statistic": "p90")",
                   R"({"parameters": {"friction_coefficient": [0.7, 0.9],
                                      "drivetrain_efficiency": [0.8, 0.9]}})");
  const BruteResult want = robust_brute_force(study);
  const std::vector<std::uint64_t> nominal = nominal_ranking(study);
  ASSERT_GT(want.ranked.size(), 3u);
  const SweepResult got = test::sweep(study, true, 2);
  std::istringstream csv(results_csv(study, got));
  std::string line;
  std::getline(csv, line);
  EXPECT_TRUE(
      line.ends_with(",robust_time_to_distance_s,time_to_distance_s_min,"
                     "time_to_distance_s_mean,time_to_distance_s_p10,"
                     "time_to_distance_s_p90,time_to_distance_s_max,"
                     "share_of_scenarios_meeting_limits,nominal_rank"))
      << line;
  bool some_rank_moved = false, some_infeasible_at_nominal = false;
  for (const BruteDesign& b : want.ranked) {
    ASSERT_TRUE(std::getline(csv, line));
    const auto at = std::find(nominal.begin(), nominal.end(), b.index);
    const std::string rank = at == nominal.end() ? "" : std::to_string(at - nominal.begin() + 1);
    some_infeasible_at_nominal = some_infeasible_at_nominal || rank.empty();
    const auto robust_rank = static_cast<std::size_t>(&b - want.ranked.data()) + 1;
    some_rank_moved = some_rank_moved || (!rank.empty() && rank != std::to_string(robust_rank));
    const RobustSpread& r = b.spread;
    std::string tail;
    for (const double v : {r.statistic, r.min, r.mean, r.p10, r.p90, r.max, r.share_meeting}) {
      tail += "," + format_value(v);
    }
    EXPECT_TRUE(line.ends_with(tail + "," + rank)) << line << "\nwant ..." << tail << "," << rank;
  }
  EXPECT_TRUE(some_rank_moved);
  EXPECT_TRUE(some_infeasible_at_nominal);
  const std::string json = results_json(study, got, make_design_review(study, got));
  EXPECT_NE(json.find(R"("ranked_by": "p90 time_to_distance_s across 4 scenarios")"),
            std::string::npos);
  EXPECT_NE(json.find(R"("across_scenarios": {)"), std::string::npos);
}

// A baseline in an uncertain study is ranked, and compared with #1, by the statistic across the
// scenarios: the brute force's third design has two designs ahead of it and loses to #1 by the
// difference of their worst times.
TEST(RobustSweep, TheBaselineIsComparedByTheStatistic) {
  Study study = robust_study(kTraction, R"("minimize": "time_to_distance_s", "distance_ft": 16,
                   "statistic": "worst")",
                             kMuEtaGrid);
  const BruteResult want = robust_brute_force(study);
  ASSERT_GT(want.ranked.size(), 3u);
  const BruteDesign& third = want.ranked[2];
  ASSERT_LT(want.ranked[0].statistic, third.statistic);
  study.baseline = Baseline{"", Grid(study).design_at(third.index)};
  const SweepResult got = test::sweep(study, true, 2);
  ASSERT_TRUE(got.baseline.has_value());
  ASSERT_TRUE(got.baseline->ahead.has_value());
  EXPECT_EQ(*got.baseline->ahead, 2u);
  const auto gain = objective_gain(study, got);
  ASSERT_TRUE(gain.has_value());
  EXPECT_EQ(gain->absolute, third.statistic - want.ranked[0].statistic);
  EXPECT_NE(
      baseline_console(study, got)
          .find("better in the worst time_to_distance_s across 9 scenarios than the baseline: " +
                format_significant(want.ranked[0].statistic, 5) + " against " +
                format_significant(third.statistic, 5)),
      std::string::npos)
      << baseline_console(study, got);
}

// A study without a statistic ranks by the worst scenario.
TEST(RobustSweep, TheStatisticDefaultsToTheWorst) {
  const Study study =
      robust_study("", R"("minimize": "time_to_distance_s", "distance_ft": 16)", kMuEtaGrid);
  ASSERT_TRUE(study.objective->statistic.has_value());
  EXPECT_EQ(study.objective->statistic->kind, RobustStatistic::Kind::worst);
}

// A robot in the physical model with a thermal network and a 20 s match of every segment kind,
// at three current limits, judged on its match's peak winding temperature; `friction` its
// nominal friction, `uncertainty` the study's block, `more_limits` limits after that one.
Study match_study(const std::string& friction, const std::string& uncertainty,
                  const std::string& more_limits = "") {
  return test::study_from(R"({"name": "match", "model": "physical", "parameters": {
      "motor_resistance_ohm": 0.035, "motor_no_load_current_a": 1.8,
      "battery_resistance_ohm": 0.015, "motor_winding_to_case_k_per_w": 0.5,
      "motor_case_to_ambient_k_per_w": 4, "motor_heat_capacity_j_per_k": 20,
      "motor_case_heat_capacity_j_per_k": 90, "motor_max_winding_temperature_c": 120,
      "battery_capacity_mah": 1300, "wheelbase_in": 8, "track_width_in": 12,
      "current_limit_a": [20, 30, 40], "friction_coefficient": )" +
                          friction + R"(},
    "match": {"duration_s": 20, "cycle": [{"sprint_ft": 16}, {"push_s": 3},
                                          {"turn_deg": 180}, {"rest_s": 2}]},
    "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": 5.0},
    "constraints": {"limits": [{"metric": "match_peak_winding_temperature_c", "max": 120})" +
                          more_limits + R"(]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "output": {"top": 10})" +
                          (uncertainty.empty() ? "" : R"(, "uncertainty": )" + uncertainty) + "}");
}

// At 20 A the current-limited torque pivots the robot at friction 1.0 with 7 % to spare
// (turn_force_ratio 1.07); the pivot's scrub grows with the friction and that torque does not, so
// at 1.1 (1.07 / 1.1 < 1) it cannot pivot and its match is unreachable. At 30 and 40 A it pivots
// at both frictions. The 20 A design is then unreachable, as a scenario that does not reach the
// objective makes it, not rejected by the limit on the match's temperature that reads nothing.
TEST(RobustSweep, AScenarioWhoseMatchIsUnreachableIsUnreachable) {
  const Study study = match_study("1.0", R"({"parameters": {"friction_coefficient": [0.9, 1.1]}})");
  const SweepResult got = test::sweep(study, true, 2);
  EXPECT_EQ(got.counts.total, 3u);
  EXPECT_EQ(got.counts.feasible, 2u);
  EXPECT_EQ(got.counts.by_verdict[static_cast<std::size_t>(Verdict::unreachable)], 1u);
  EXPECT_EQ(got.counts.by_verdict[static_cast<std::size_t>(Verdict::limits)], 0u);
  expect_matches_brute_force(study);
}

// One scenario at friction 1.1, the nominal value: the plain study's counts, where the 20 A
// design's unreachable match makes it unreachable.
TEST(RobustSweep, OneNominalScenarioOfAMatchStudyGivesThePlainStudy) {
  const SweepResult want = test::sweep(match_study("1.1", ""), true, 1);
  ASSERT_EQ(want.counts.by_verdict[static_cast<std::size_t>(Verdict::unreachable)], 1u);
  for (const char* statistic : {"worst", "mean", "p50"}) {
    SCOPED_TRACE(statistic);
    Study robust = match_study("1.1", R"({"parameters": {"friction_coefficient": [1.1]}})");
    robust.objective->statistic = parse_statistic(statistic);
    const SweepResult got = test::sweep(robust, true, 2);
    expect_same_counts(got.counts, want.counts);
  }
}

// A limit after the one on the match that every design fails (no robot here reaches 1000 mph):
// the 20 A design, whose match is unreachable at friction 1.1, fails it like the others, in the
// nominal study as in one nominal scenario, whatever the limits' order.
TEST(RobustSweep, ALimitFailedAfterOneOnAnUnreachableMatchRejectsAsAtTheNominalValues) {
  const std::string too_fast = R"({"metric": "top_speed_mph", "min": 1000})";
  const SweepResult want = test::sweep(match_study("1.1", "", ", " + too_fast), true, 1);
  EXPECT_EQ(want.counts.by_verdict[static_cast<std::size_t>(Verdict::limits)], 3u);
  EXPECT_EQ(want.counts.by_verdict[static_cast<std::size_t>(Verdict::unreachable)], 0u);
  const Study robust =
      match_study("1.1", R"({"parameters": {"friction_coefficient": [1.1]}})", ", " + too_fast);
  expect_same_counts(test::sweep(robust, true, 2).counts, want.counts);
}

}  // namespace
}  // namespace drivesweep
