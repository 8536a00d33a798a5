// Tests of search_buildable (src/search/buildable_search.cpp), the exact search over the
// buildable designs that looks parameters up instead of enumerating them. The reference is a
// brute-force nested loop written here over the values each study lists, judging every design
// with the grid's Evaluator (tested on its own) and counting, by hand, the first constraint and
// the first limit each design fails, the designs that pass the geometric checks and the front
// axles they share.

#include "drivesweep/search/buildable_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

struct Axis {
  double Design::*member;
  std::vector<double> values;  // the study's, in its order
};

// The study's varying parameters in parameter_table order (the grid's, last fastest), written
// out as the study file below lists them.
const std::vector<Axis> kAxes{
    {&Design::current_limit_a, {40, 80}},
    {&Design::front_wheel_diameter_in, {2, 2.5, 3}},
    {&Design::front_pulley_teeth, {18, 20, 22}},
    {&Design::rear_wheel_diameter_in, {2.5, 3, 3.5, 4}},
    {&Design::rear_pulley_teeth, {20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34}},
    {&Design::rear_motor_pulley_teeth, {24, 30}}};
constexpr std::uint64_t kRearBelts = 15 * 2;  // rear pulley x rear motor pulley

std::string study_text(const std::string& extra_parameter) {
  return test::StudyText{
      .parameters = R"("current_limit_a": [40, 80], "front_wheel_diameter_in": [2, 2.5, 3],
          "front_pulley_teeth": {"from": 18, "to": 22, "step": 2},
          "rear_wheel_diameter_in": [2.5, 3, 3.5, 4],
          "rear_pulley_teeth": {"from": 20, "to": 34, "step": 1},
          "rear_motor_pulley_teeth": [24, 30])" +
                    extra_parameter,
      .constraints = R"("ride_height": {"rear_radius_minus_front_radius_in": 0.5},
          "wheel_speed_match": {"max_mismatch_percent": 2},
          "limits": [{"metric": "traction_ratio", "min": 1},
                     {"metric": "top_speed_mph", "max": 19}])",
      .objective = R"("minimize": "time_to_distance_s", "distance_ft": 16)",
      .search = R"("method": "nlopt")"}
      .json();
}

struct Reference {
  Counts counts;
  std::vector<std::uint64_t> first_failing_limit;
  std::uint64_t geometric_passes = 0;  // designs meeting the ride height and the match
  std::uint64_t front_axles = 0;       // of those, distinct designs but for the rear belt
  struct Ranked {
    double key;
    double mismatch_key;  // the secondary objective: the mismatch in units of 1e-9 %
    std::uint64_t index;
    Design design;
    Metrics metrics;
  };
  std::vector<Ranked> best;  // every feasible design, best first
};

Reference brute_force(const Study& study, Design base) {
  const Evaluator evaluator(study);
  Reference r;
  r.first_failing_limit.assign(study.constraints.limits.size(), 0);
  std::set<std::uint64_t> front_axles;
  std::uint64_t index = 0;
  std::function<void(std::size_t)> loop = [&](std::size_t level) {
    if (level < kAxes.size()) {
      for (const double v : kAxes[level].values) {
        base.*kAxes[level].member = v;
        loop(level + 1);
      }
      return;
    }
    const Evaluation e = evaluator.evaluate(base);
    ++r.counts.total;
    if (e.verdict != Verdict::ride_height && e.verdict != Verdict::wheel_speed_match) {
      ++r.geometric_passes;
      front_axles.insert(index / kRearBelts);
    }
    if (e.verdict == Verdict::feasible) {
      ++r.counts.feasible;
      r.best.push_back({evaluator.objective_key(e.objective),
                        std::nearbyint(e.metrics[Metric::wheel_speed_mismatch_percent] / 1e-9),
                        index, base, e.metrics});
    } else {
      ++r.counts.by_verdict[static_cast<std::size_t>(e.verdict)];
    }
    if (e.verdict == Verdict::limits) {
      for (std::size_t i = 0; i < study.constraints.limits.size(); ++i) {
        const MetricLimit& l = study.constraints.limits[i];
        const double x = e.metrics[l.metric];
        if (std::isnan(x) || (l.min && x < *l.min) || (l.max && x > *l.max)) {
          ++r.first_failing_limit[i];
          break;
        }
      }
    }
    ++index;
  };
  loop(0);
  r.front_axles = front_axles.size();
  std::sort(
      r.best.begin(), r.best.end(), [](const Reference::Ranked& a, const Reference::Ranked& b) {
        return std::tie(a.key, a.mismatch_key, a.index) < std::tie(b.key, b.mismatch_key, b.index);
      });
  return r;
}

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Runs search_buildable on the study and compares it with the brute-force loop.
BuildableResult expect_matches_brute_force(const Study& study, const Reference& want) {
  const SearchSpace space(study);
  BuildableOptions options;
  options.top = 6;
  const BuildableResult got = search_buildable(StudyEvaluation(study), space, options);
  EXPECT_FALSE(got.interrupted);
  EXPECT_EQ(got.counts.total, want.counts.total);
  EXPECT_EQ(got.counts.feasible, want.counts.feasible);
  EXPECT_EQ(got.counts.by_verdict, want.counts.by_verdict);
  EXPECT_EQ(got.counts.by_limit, want.first_failing_limit);
  EXPECT_EQ(got.designs_judged, want.geometric_passes);
  EXPECT_LT(got.designs_checked, want.counts.total);  // the looked-up values were not enumerated
  EXPECT_EQ(got.continuous_runs, 0u);
  const std::size_t n = std::min<std::size_t>(options.top, want.best.size());
  EXPECT_EQ(got.candidates.size(), n);
  for (std::size_t i = 0; i < std::min(n, got.candidates.size()); ++i) {
    SCOPED_TRACE("rank " + std::to_string(i + 1));
    const Candidate& c = got.candidates[i];
    EXPECT_EQ(c.rank, i + 1);
    EXPECT_EQ(c.grid_index, want.best[i].index);
    for (const ParameterInfo& p : parameter_table()) {
      EXPECT_EQ(c.design.*p.member, want.best[i].design.*p.member) << p.name;
    }
    for (const MetricInfo& m : metric_table()) {
      EXPECT_TRUE(same_bits(c.metrics[m.metric], want.best[i].metrics[m.metric])) << m.name;
    }
  }
  return got;
}

TEST(BuildableSearch, EnumeratesOnlyTheAxesNoConstraintFixes) {
  // The rear wheel follows the front through the ride height and the rear belt through the
  // wheel-speed match: current x front wheel x front pulley are built, 2 x 3 x 3.
  const Study study = test::study_from(study_text(""));
  const SearchSpace space(study);
  EXPECT_EQ(buildable_combinations(StudyEvaluation(study), space), 18.0);
  const BuildableResult r = search_buildable(StudyEvaluation(study), space, BuildableOptions{});
  ASSERT_EQ(r.lookups.size(), 2u);
  EXPECT_EQ(r.lookups[0].parameter, find_parameter("rear_wheel_diameter_in"));
  EXPECT_EQ(r.lookups[0].by, Verdict::ride_height);
  EXPECT_EQ(r.lookups[1].parameter, find_parameter("rear_pulley_teeth"));
  EXPECT_EQ(r.lookups[1].by, Verdict::wheel_speed_match);
}

TEST(BuildableSearch, CountsAndRankingAreTheBruteForceLoopsAndRearBeltsShareTheFrontAxle) {
  const Study study = test::study_from(study_text(""));
  const Reference want = brute_force(study, study.base);
  ASSERT_EQ(want.counts.total, 2u * 3 * 3 * 4 * 15 * 2);
  // The study exercises every verdict and both limits.
  ASSERT_GT(want.counts.rejected(Verdict::ride_height), 0u);
  ASSERT_GT(want.counts.rejected(Verdict::wheel_speed_match), 0u);
  ASSERT_GT(want.first_failing_limit[0], 0u);
  ASSERT_GT(want.first_failing_limit[1], 0u);
  ASSERT_GT(want.counts.feasible, 6u);
  ASSERT_LT(want.front_axles, want.geometric_passes);
  const BuildableResult got = expect_matches_brute_force(study, want);
  // Without a rear pulley inertia the designs of one front axle share its motion (eq. 44).
  EXPECT_EQ(got.model_evaluations, want.front_axles);
}

TEST(BuildableSearch, ARearPulleyInertiaEvaluatesEveryDesignOnItsOwn) {
  const Study study = test::study_from(study_text(R"(, "rear_pulley_inertia_kg_m2": 1e-4)"));
  const Reference want = brute_force(study, study.base);
  ASSERT_GT(want.counts.feasible, 6u);
  const BuildableResult got = expect_matches_brute_force(study, want);
  EXPECT_EQ(got.model_evaluations, want.geometric_passes);
}

TEST(BuildableSearch, AStopBeforeTheRunEndsItMarkedInterrupted) {
  const Study study = test::study_from(study_text(""));
  const SearchSpace space(study);
  const std::atomic<bool> stop{true};
  BuildableOptions options;
  options.stop = &stop;
  const BuildableResult r = search_buildable(StudyEvaluation(study), space, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.counts.total, 2160u);
  EXPECT_LT(r.counts.evaluated(), r.counts.total);
  EXPECT_TRUE(r.candidates.empty());
}

}  // namespace
}  // namespace drivesweep
