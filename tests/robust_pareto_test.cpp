// The Pareto front of an uncertain study against a brute force written here: the designs that
// meet the study's limits as the robust ranking judges them (robust_brute_force), each run in
// every scenario through the plain one-design model (compute_metrics), each Pareto metric's
// statistic taken by its definition (axis_statistics.hpp), and the front found by comparing
// every pair of designs (all_pairs_front).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"
#include "support/pareto_brute_force.hpp"
#include "support/robust_brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::FrontPoint;
using test::RefGroup;

// 1080 raw designs: level wheel pairs, matched pulleys, gears from tall to short and currents at
// which some designs break traction on one floor and not on another; the faster designs have the
// smaller traction margin.
constexpr const char* kParameters = R"(
    "gearbox_reduction": [6, 8, 10, 12, 14, 16, 18, 20, 24],
    "front_motor_pulley_teeth": [14, 18],
    "rear_motor_pulley_teeth": [14, 18],
    "front_wheel_diameter_in": [2.5, 3],
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [20, 40, 60, 80, 100])";

std::string study_text(const std::string& limits, const std::string& objective,
                       const std::string& pareto, const std::string& uncertainty,
                       const std::string& total_time_s = "2.0") {
  return R"({"name": "robust_pareto", "parameters": {)" + std::string(kParameters) +
         R"(}, "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
         "wheel_speed_match": {"max_mismatch_percent": 0.5})" +
         limits + R"(}, "objective": {)" + objective +
         R"(}, "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": )" +
         total_time_s + R"(}, "output": {"top": 50}, "report": {"pareto": )" + pareto + "}" +
         (uncertainty.empty() ? "" : R"(, "uncertainty": )" + uncertainty) + "}";
}

// The statistic of `values` (smaller is better, in scenario order), by its definition.
double statistic_of(const std::vector<double>& values, const RobustStatistic& s) {
  switch (s.kind) {
    case RobustStatistic::Kind::worst:
      return *std::max_element(values.begin(), values.end());
    case RobustStatistic::Kind::mean: {
      double sum = 0;
      for (const double v : values) sum += v;
      return sum / static_cast<double>(values.size());
    }
    case RobustStatistic::Kind::percentile:
      break;
  }
  return test::nearest_rank(values, s.percentile);
}

// Each design that passes the robust ranking's verdict, with its Pareto keys across the
// scenarios: a metric's values made "smaller is better" (a maximised one negated), any value
// not finite as +infinity, the statistic of those, rounded to 40 bits of mantissa.
std::vector<FrontPoint> robust_points(const Study& study) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  const ScenarioSet scenarios(*study.uncertainty);
  std::vector<FrontPoint> points;
  for (const test::BruteDesign& b : test::robust_brute_force(study).ranked) {
    Design d;
    grid.design_at(b.index, d);
    std::vector<std::vector<double>> values(study.report.pareto.size());
    for (std::uint64_t s = 0; s < scenarios.size(); ++s) {
      Design ds = d;
      scenarios.apply(s, ds);
      Metrics m = compute_metrics(ds, study.simulation, study.distance_m);
      evaluator.set_belt_metrics(ds, m);
      for (std::size_t a = 0; a < study.report.pareto.size(); ++a) {
        const ParetoMetric& axis = study.report.pareto[a];
        const double v = m[axis.metric];
        values[a].push_back(!std::isfinite(v) ? std::numeric_limits<double>::infinity()
                            : axis.maximize   ? -v
                                              : v);
      }
    }
    FrontPoint p{b.index, {}};
    for (const std::vector<double>& v : values) {
      p.keys.push_back(test::rounded_to_40_bits(statistic_of(v, *study.objective->statistic)));
    }
    points.push_back(std::move(p));
  }
  return points;
}

SweepResult sweep_with_front(const Study& study, unsigned jobs, bool prune = true) {
  SweepOptions o;
  o.jobs = jobs;
  o.top = study.top;
  o.prune = prune;
  o.make_observer = review_observer_factory(study);
  return run_sweep(study, o);
}

void expect_front_matches_brute_force(const Study& study, std::size_t at_least = 3) {
  const std::vector<RefGroup> want = test::all_pairs_front(robust_points(study));
  ASSERT_GE(want.size(), at_least);
  for (const auto& [jobs, prune] :
       {std::pair{1u, true}, std::pair{2u, true}, std::pair{2u, false}}) {
    const SweepResult r = sweep_with_front(study, jobs, prune);
    const ReviewObserver* observer = review_observer(r);
    ASSERT_NE(observer, nullptr);
    ASSERT_NE(observer->pareto(), nullptr);
    test::expect_same_front(observer->pareto()->sorted(), want,
                            "jobs " + std::to_string(jobs) + (prune ? "" : ", --no-prune"));
  }
}

constexpr const char* kMuEtaGrid = R"({"parameters": {
    "friction_coefficient": [0.7, 0.9, 1.1], "drivetrain_efficiency": [0.7, 0.8, 0.9]}})";

// The worst of nine scenarios over three metrics; the traction limit in every scenario rejects
// designs that would pass at the nominal friction.
TEST(RobustPareto, WorstCaseFrontMatchesTheBruteForce) {
  const Study study = test::study_from(
      study_text(R"(, "limits": [{"metric": "traction_ratio", "min": 1.0}])",
                 R"("minimize": "time_to_distance_s", "distance_ft": 16)",
                 R"([{"minimize": "time_to_distance_s"}, {"maximize": "traction_ratio"},
                     {"maximize": "top_speed_mph"}])",
                 kMuEtaGrid));
  ASSERT_GT(test::robust_brute_force(study).counts.by_limit[0], 0u);
  expect_front_matches_brute_force(study);
}

// The mean of Sobol draws, a top speed maximised: the time to 16 ft, not reached in some
// scenarios of a 1.6 s run, is a Pareto metric of designs that stay feasible (+infinity there).
TEST(RobustPareto, MeanFrontWithUnreachedScenariosMatchesTheBruteForce) {
  const Study study = test::study_from(
      study_text("", R"("maximize": "top_speed_mph", "distance_ft": 16, "statistic": "mean")",
                 R"([{"minimize": "time_to_distance_s"}, {"maximize": "top_speed_mph"},
          {"maximize": "traction_ratio"}])",
                 R"({"parameters": {
      "friction_coefficient": {"distribution": "uniform", "from": 0.7, "to": 1.1},
      "drivetrain_efficiency": {"distribution": "triangular", "from": 0.7, "mode": 0.8,
                                "to": 0.9}}, "samples": 8, "seed": 5})",
                 "1.0"));
  const std::vector<FrontPoint> points = robust_points(study);
  ASSERT_TRUE(
      std::ranges::any_of(points, [](const FrontPoint& p) { return std::isinf(p.keys[0]); }));
  expect_front_matches_brute_force(study);
}

// A percentile of random draws with a traction limit that must hold in 60 % of them; a
// maximised metric's p70 is the value that 70 % of the scenarios do at least as well as.
TEST(RobustPareto, PercentileFrontWithAProbabilityLimitMatchesTheBruteForce) {
  const Study study = test::study_from(
      study_text(R"(, "limits": [{"metric": "traction_ratio", "min": 1.0, "probability": 0.6}])",
                 R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p70")",
                 R"([{"minimize": "time_to_distance_s"}, {"maximize": "traction_ratio"}])",
                 R"({"parameters": {
      "friction_coefficient": {"distribution": "normal", "mean": 0.9, "sd": 0.15},
      "total_weight_lb": [28, 32]}, "samples": 6, "seed": 11, "sampling": "random"})"));
  const test::BruteResult brute = test::robust_brute_force(study);
  ASSERT_GT(brute.counts.by_limit[0], 0u);
  ASSERT_TRUE(std::ranges::any_of(
      brute.ranked, [](const test::BruteDesign& b) { return b.spread.share_meeting < 1; }));
  expect_front_matches_brute_force(study);
}

// A belt metric on the front: the belts' metrics are set in every scenario for it, though
// neither the objective nor a limit reads one.
TEST(RobustPareto, ABeltMetricOnTheFrontMatchesTheBruteForce) {
  const Study study =
      test::study_from(study_text(R"(,
    "belts": {"front": {"pitch_mm": 5, "center_distance_in": 3.0, "lengths_teeth": "any",
                        "tolerance_in": 0.05}},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])",
                                  R"("minimize": "time_to_distance_s", "distance_ft": 16)",
                                  R"([{"minimize": "time_to_distance_s"},
                                                      {"maximize": "front_belt_center_error_in"}])",
                                  kMuEtaGrid));
  expect_front_matches_brute_force(study, 2);
}

// The files of a run with its Pareto front, built as `run` builds them.
struct RunFiles {
  std::string pareto_csv, results_json, report_md, plot_data;
};

RunFiles run_files(const Study& study, unsigned jobs) {
  const SweepResult r = sweep_with_front(study, jobs);
  const DesignReview review = make_design_review(study, r);
  return {pareto_csv(study, *review.pareto), results_json(study, r, review),
          report_markdown(study, r, review, PlotOutcome{}),
          plan_plots(study, r, review).data.dump()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

constexpr const char* kTwoMetrics =
    R"([{"minimize": "time_to_distance_s"}, {"maximize": "traction_ratio"}])";

// One scenario at the nominal values: the plain study's pareto.csv, each line followed by the
// Pareto metrics' columns again (the statistics of one value are that value), whatever the
// statistic.
TEST(RobustPareto, OneNominalScenarioGivesThePlainStudysFront) {
  const std::string limits = R"(, "limits": [{"metric": "traction_ratio", "min": 1.0}])";
  const std::string objective = R"("minimize": "time_to_distance_s", "distance_ft": 16)";
  const Study plain = test::study_from(study_text(limits, objective, kTwoMetrics, ""));
  const std::vector<std::string> plain_lines = lines_of(run_files(plain, 1).pareto_csv);
  ASSERT_GE(plain_lines.size(), 4u);
  const std::vector<std::string> header = fields_of(plain_lines[0]);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t time = column("time_to_distance_s"), margin = column("traction_ratio");
  ASSERT_LT(margin, header.size());
  std::string want = plain_lines[0] + ",robust_time_to_distance_s,robust_traction_ratio\n";
  for (std::size_t i = 1; i < plain_lines.size(); ++i) {
    const std::vector<std::string> f = fields_of(plain_lines[i]);
    want += plain_lines[i] + "," + f[time] + "," + f[margin] + "\n";
  }
  for (const char* statistic : {"worst", "mean", "p50"}) {
    SCOPED_TRACE(statistic);
    const Study robust = test::study_from(
        study_text(limits, objective + R"(, "statistic": ")" + statistic + "\"", kTwoMetrics,
                   R"({"parameters": {"friction_coefficient": [1]}})"));
    ASSERT_EQ(robust.base.friction_coefficient, 1.0);  // the nominal value
    EXPECT_EQ(run_files(robust, 2).pareto_csv, want);
  }
}

// The same bytes for one thread or two: pareto.csv, results.json, report.md and the plot data.
TEST(RobustPareto, TheFilesDoNotDependOnTheThreads) {
  const Study study = test::study_from(
      study_text(R"(, "limits": [{"metric": "traction_ratio", "min": 1.0}])",
                 R"("minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p90")",
                 kTwoMetrics, kMuEtaGrid));
  const RunFiles one = run_files(study, 1), two = run_files(study, 2);
  EXPECT_EQ(one.pareto_csv, two.pareto_csv);
  EXPECT_EQ(one.results_json, two.results_json);
  EXPECT_EQ(one.report_md, two.report_md);
  EXPECT_EQ(one.plot_data, two.plot_data);
  EXPECT_NE(one.report_md.find("| p90 time s |"), std::string::npos) << one.report_md;
  EXPECT_NE(one.plot_data.find(R"("title":"Pareto front on p90 )"), std::string::npos);
}

}  // namespace
}  // namespace drivesweep
