// Tests of the streamed Pareto archive (src/report/pareto_archive.cpp, pareto_front.cpp).
// The reference is a brute-force all-pairs front written plainly here: every feasible design of
// the grid, each compared with every other on the listed metrics (rounded to 40 bits of
// mantissa, as the ranking rounds its ties), the non-dominated ones grouped by identical
// values. Only feasibility (Evaluator) and the metric values (compute_metrics) are shared with
// the code under test; both are tested on their own.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/pareto_archive.hpp"
#include "drivesweep/report/pareto_front.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"
#include "support/pareto_brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::all_pairs_front;
using test::expect_same_front;
using test::FrontPoint;
using test::RefGroup;
using test::rounded_to_40_bits;
using test::study_from;

// Synced, level designs over two pulleys and the wheels: two metrics.
constexpr std::string_view kPulleys = R"({
  "parameters": {
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": [2, 2.5, 3],
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [50, 60]
  },
  "constraints": {
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5}
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "report": {"pareto": [{"minimize": "time_to_distance_s"}, {"maximize": "top_speed_mph"}]}
})";

// No constraints, three metrics that pull apart (time, pushing force, top speed).
constexpr std::string_view kThreeMetrics = R"({
  "parameters": {
    "current_limit_a": {"from": 40, "to": 100, "step": 10},
    "gearbox_reduction": [12, 15, 19, 24],
    "front_wheel_diameter_in": [2, 2.5, 3, 3.5],
    "front_pulley_teeth": {"from": 16, "to": 24, "step": 1}
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "report": {"pareto": [{"minimize": "time_to_distance_s"},
                        {"maximize": "pushing_force_robot_n"},
                        {"maximize": "top_speed_mph"}]}
})";

// Several designs per metric vector: the centre of gravity changes only the normal loads, which
// are not Pareto metrics, and many tooth pairs reach the same ratio (20/30 = 24/36 = ...).
constexpr std::string_view kTies = R"({
  "parameters": {
    "cog_from_rear_contact_in": [2, 3, 4],
    "cog_to_front_contact_in": 4,
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_motor_pulley_teeth": {"from": 12, "to": 36, "step": 3},
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"},
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_wheel_diameter_in": [2, 3],
    "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
    "current_limit_a": [60, 100]
  },
  "constraints": {"limits": [{"metric": "traction_ratio", "min": 1}]},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "report": {"pareto": [{"minimize": "time_to_distance_s"}, {"maximize": "top_speed_mph"},
                        {"minimize": "max_accel_g"}]}
})";

// Ranked by top speed over 1 s, so some feasible designs never reach 16 ft: an infinite time
// is the worst value, never a winner.
constexpr std::string_view kUnreached = R"({
  "parameters": {
    "gearbox_reduction": {"from": 4, "to": 30, "step": 2},
    "current_limit_a": [20, 40, 60, 80]
  },
  "simulation": {"total_time_s": 1.0},
  "objective": {"maximize": "top_speed_mph", "distance_ft": 16},
  "report": {"pareto": [{"minimize": "time_to_distance_s"}, {"maximize": "top_speed_mph"}]}
})";

// --- the brute-force reference ------------------------------------------------------------

std::vector<double> plain_keys(const Study& study, const Metrics& m) {
  std::vector<double> k;
  for (const ParetoMetric& p : study.report.pareto) {
    double v = m[p.metric];
    if (std::isnan(v)) {
      v = std::numeric_limits<double>::infinity();
    } else if (p.maximize) {
      v = -v;
    }
    k.push_back(rounded_to_40_bits(v));
  }
  return k;
}

std::vector<FrontPoint> feasible_points(const Study& study) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  std::vector<FrontPoint> out;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Evaluation e = evaluator.evaluate(grid.design_at(i));
    if (e.verdict == Verdict::feasible) out.push_back({i, plain_keys(study, e.metrics)});
  }
  return out;
}

std::vector<RefGroup> brute_force_front(const Study& study) {
  return all_pairs_front(feasible_points(study));
}

SweepResult sweep_with_archive(const Study& study, unsigned jobs) {
  SweepOptions o;
  o.jobs = jobs;
  o.top = 5;
  o.make_observer = review_observer_factory(study);
  return run_sweep(study, o);
}

class StreamedParetoMatchesBruteForce : public ::testing::TestWithParam<std::string_view> {};

TEST_P(StreamedParetoMatchesBruteForce, ForAnyNumberOfThreads) {
  const Study study = study_from(GetParam());
  const std::vector<RefGroup> want = brute_force_front(study);
  ASSERT_FALSE(want.empty());
  for (unsigned jobs : {1u, 2u, 3u, 8u}) {
    const SweepResult r = sweep_with_archive(study, jobs);
    const ReviewObserver* observer = review_observer(r);
    ASSERT_NE(observer, nullptr);
    ASSERT_NE(observer->pareto(), nullptr);
    EXPECT_FALSE(observer->pareto()->overflowed());
    expect_same_front(observer->pareto()->sorted(), want, "jobs " + std::to_string(jobs));
  }
}

INSTANTIATE_TEST_SUITE_P(Studies, StreamedParetoMatchesBruteForce,
                         ::testing::Values(kPulleys, kThreeMetrics, kTies, kUnreached));

TEST(ParetoArchive, TheTestStudiesExerciseGroupsAndLongFronts) {
  // Guards the brute-force comparison against trivial fronts.
  for (const RefGroup& g : brute_force_front(study_from(kTies))) EXPECT_GE(g.count, 3u);
  // Designs #1-#3 of kPulleys reach the same K_sys through other wheels and pulleys: their
  // times differ by round-off only and must group, not dominate one another.
  std::uint64_t largest_group = 0;
  for (const RefGroup& g : brute_force_front(study_from(kPulleys))) {
    largest_group = std::max(largest_group, g.count);
  }
  EXPECT_GE(largest_group, 3u);
  EXPECT_GE(brute_force_front(study_from(kThreeMetrics)).size(), 10u);
  bool unreached_on_front = false;
  for (const RefGroup& g : brute_force_front(study_from(kUnreached))) {
    unreached_on_front = unreached_on_front || std::isinf(g.keys[0]);
  }
  EXPECT_TRUE(unreached_on_front) << "the fastest design never reaches 16 ft in 1 s";
}

TEST(ParetoArchive, AnySplitAndOrderMergesToTheSameFront) {
  const Study study = study_from(kThreeMetrics);
  const Grid grid(study);
  const Evaluator evaluator(study);
  struct Seen {
    std::uint64_t index;
    Design d;
    Metrics m;
  };
  std::vector<Seen> seen;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design d = grid.design_at(i);
    const Evaluation e = evaluator.evaluate(d);
    if (e.verdict == Verdict::feasible) seen.push_back({i, d, e.metrics});
  }
  const std::vector<RefGroup> want = brute_force_front(study);
  std::mt19937 random(12345);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(seen.begin(), seen.end(), random);
    const std::size_t parts = 1 + static_cast<std::size_t>(trial) * 2;
    std::vector<std::unique_ptr<ParetoArchive>> archives;
    for (std::size_t p = 0; p < parts; ++p) {
      archives.push_back(std::make_unique<ParetoArchive>(study.report.pareto));
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      archives[random() % parts]->observe(seen[i].index, seen[i].d, seen[i].m);
    }
    for (std::size_t p = 1; p < parts; ++p) archives[0]->merge(*archives[p]);
    expect_same_front(archives[0]->sorted(), want, "trial " + std::to_string(trial));
  }
}

// --- dominance, grouping, cap and knee on hand-made points -----------------------------------

Metrics with(double time_s, double top_mph) {
  Metrics m;
  m[Metric::time_to_distance_s] = time_s;
  m[Metric::top_speed_mph] = top_mph;
  return m;
}

const std::vector<ParetoMetric> kTimeAndSpeed{{Metric::time_to_distance_s, false},
                                              {Metric::top_speed_mph, true}};

TEST(ParetoArchive, KeepsOnlyTheNonDominatedAndGroupsEqualOnes) {
  ParetoArchive a(kTimeAndSpeed);
  a.observe(7, Design{}, with(1.0, 20));
  a.observe(3, Design{}, with(1.0, 20));  // same values: grouped, lower index represents
  a.observe(9, Design{}, with(1.2, 25));  // a trade-off: kept
  a.observe(1, Design{}, with(1.1, 19));  // dominated by (1.0, 20): dropped
  a.observe(5, Design{}, with(1.0, 20 * (1 + 1e-15)));  // round-off: grouped
  a.observe(2, Design{}, with(1.2, 24));                // dominated by (1.2, 25)
  const auto front = a.sorted();
  ASSERT_EQ(front.size(), 2u);
  EXPECT_EQ(front[0].grid_index, 3u);
  EXPECT_EQ(front[0].count, 3u);
  EXPECT_EQ(front[1].grid_index, 9u);
  EXPECT_EQ(front[1].count, 1u);
  a.observe(0, Design{}, with(0.9, 30));  // dominates both
  ASSERT_EQ(a.sorted().size(), 1u);
  EXPECT_EQ(a.sorted()[0].grid_index, 0u);
}

TEST(ParetoArchive, CapDropsTheHighestGridIndexAndSaysSo) {
  ParetoArchive a(kTimeAndSpeed, 2);
  a.observe(4, Design{}, with(1.0, 10));
  a.observe(8, Design{}, with(1.1, 11));
  EXPECT_FALSE(a.overflowed());
  a.observe(6, Design{}, with(1.2, 12));
  EXPECT_TRUE(a.overflowed());
  EXPECT_EQ(a.dropped_groups(), 1u);
  const auto front = a.sorted();
  ASSERT_EQ(front.size(), 2u);
  EXPECT_EQ(front[0].grid_index, 4u);
  EXPECT_EQ(front[1].grid_index, 6u);
}

TEST(ParetoFront, KneeIsNearestTheUtopiaPointInNormalisedSpace) {
  // Time 1.0-2.0 s and top speed 10-30 mph. Normalised (0 = best): (0, 1), (0.2, 0.25),
  // (0.5, 0.1), (1, 0). Squared distances: 1, 0.1025, 0.26, 1: the second is the knee.
  ParetoArchive a(kTimeAndSpeed);
  a.observe(0, Design{}, with(1.0, 10));
  a.observe(1, Design{}, with(1.2, 25));
  a.observe(2, Design{}, with(1.5, 28));
  a.observe(3, Design{}, with(2.0, 30));
  const ParetoFront f = pareto_front(a);
  ASSERT_EQ(f.groups.size(), 4u);
  EXPECT_EQ(f.groups[f.knee].grid_index, 1u);
  EXPECT_EQ(f.designs, 4u);
}

TEST(ParetoFront, CapIsReportedInReportAndJson) {
  const Study study = study_from(kThreeMetrics);
  const Grid grid(study);
  const Evaluator evaluator(study);
  auto observer = std::make_unique<ReviewObserver>(study, 3);
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design d = grid.design_at(i);
    const Evaluation e = evaluator.evaluate(d);
    if (e.verdict == Verdict::feasible) observer->observe(i, d, e.metrics);
  }
  SweepResult r;
  r.observer = std::move(observer);
  const std::string md = report_markdown(study, r, make_design_review(study, r));
  EXPECT_NE(md.find("hit its cap of 3 groups"), std::string::npos) << md;
  const std::string json = results_json(study, r, make_design_review(study, r));
  EXPECT_NE(json.find("\"complete\": false"), std::string::npos) << json;
}

}  // namespace
}  // namespace drivesweep
