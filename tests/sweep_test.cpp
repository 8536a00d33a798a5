// Tests of run_sweep. For each small study below, the expected counts and ranking come from a
// plain nested-loop evaluation written here: its own loops over the values each study lists,
// its own ride-height, wheel-speed and limit checks from the spec's formulas, its own count of
// the first constraint each design fails and its own ranking by (objective, grid order), the
// objective compared at the 40 significant bits evaluator.hpp documents (README: round-off ties
// go to grid order). Only the metric values come from compute_metrics (tested elsewhere).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kMetresPerFoot = 0.3048;  // the definition of the foot, nearest double

// --- the reference: a study written out as C++ values, evaluated by nested loops -----------

struct RefAxis {
  double Design::*member;
  std::vector<double> values;  // in the study's order
};
struct RefLink {
  double Design::*target;
  double Design::*source;  // a parameter with values of its own
};
struct RefLimit {
  Metric metric;
  std::optional<double> min;
  std::optional<double> max;
};

struct RefStudy {
  std::string json;           // the same study as a study file
  Design base;                // Table 5 with the study's scalars
  std::vector<RefAxis> axes;  // the varying ones, outermost loop first (parameter_table order)
  std::vector<RefLink> links;
  std::optional<double> ride_offset_in;
  double ride_tolerance_in = 0;
  std::optional<double> max_mismatch_percent;
  std::optional<double> max_k_difference_m_per_rad;
  std::vector<RefLimit> limits;
  Metric objective = Metric::time_to_distance_s;
  bool maximize = false;
  std::optional<double> distance_m;
  SimulationSettings simulation;
  std::size_t top = 20;
};

struct RefCounts {
  std::uint64_t total = 0, feasible = 0;
  std::uint64_t ride_height = 0, wheel_speed_match = 0, limits = 0, unreachable = 0;
};
struct RefCandidate {
  std::uint64_t index;
  double objective;
  double key;  // smaller ranks first
  Design design;
  Metrics metrics;
};
struct RefResult {
  RefCounts counts;
  std::vector<RefCandidate> best;  // the top, best first
};

std::vector<double> arithmetic(double from, double step, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(from + i * step);
  return out;
}

// Spec eqs. (62)-(64): K = r / (G R) with r = d/2 in metres and R = driven / motor teeth.
double k_front(const Design& d) {
  return (d.front_wheel_diameter_in / 2 * kMetresPerInch) /
         (d.gearbox_reduction * (d.front_pulley_teeth / d.front_motor_pulley_teeth));
}
double k_rear(const Design& d) {
  return (d.rear_wheel_diameter_in / 2 * kMetresPerInch) /
         (d.gearbox_reduction * (d.rear_pulley_teeth / d.rear_motor_pulley_teeth));
}

// x rounded to 40 significant bits, ties to even (the rank key's documented precision), by the
// add-and-subtract trick: for |x| < 2^e, |x| + 2^(e+12) has its last bit worth 2^(e-40).
double rounded_to_40_bits(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  int e = 0;
  static_cast<void>(std::frexp(x, &e));
  const double c = std::ldexp(1.0, e + 12);
  const double r = (std::fabs(x) + c) - c;
  return x < 0 ? -r : r;
}

void judge(const RefStudy& s, Design d, std::uint64_t index, RefResult& r,
           std::vector<RefCandidate>& feasible) {
  for (const RefLink& link : s.links) d.*link.target = d.*link.source;
  ++r.counts.total;
  if (s.ride_offset_in) {
    const double tol = s.ride_tolerance_in > 0 ? s.ride_tolerance_in : 1e-9;
    const double rise = (d.rear_wheel_diameter_in - d.front_wheel_diameter_in) / 2;
    if (!(std::fabs(rise - *s.ride_offset_in) <= tol)) {
      ++r.counts.ride_height;
      return;
    }
  }
  const double kf = k_front(d);
  const double kr = k_rear(d);
  if (s.max_mismatch_percent && !(100 * std::fabs(kf - kr) / kf <= *s.max_mismatch_percent)) {
    ++r.counts.wheel_speed_match;
    return;
  }
  if (s.max_k_difference_m_per_rad && !(std::fabs(kf - kr) <= *s.max_k_difference_m_per_rad)) {
    ++r.counts.wheel_speed_match;
    return;
  }
  const Metrics m = compute_metrics(d, s.simulation, s.distance_m);
  for (const RefLimit& limit : s.limits) {
    const double x = m[limit.metric];
    if (std::isnan(x) || (limit.min && x < *limit.min) || (limit.max && x > *limit.max)) {
      ++r.counts.limits;
      return;
    }
  }
  const double objective = m[s.objective];
  if (!std::isfinite(objective)) {
    ++r.counts.unreachable;
    return;
  }
  ++r.counts.feasible;
  const double key = rounded_to_40_bits(s.maximize ? -objective : objective);
  feasible.push_back({index, objective, key, d, m});
}

RefResult reference_sweep(const RefStudy& s) {
  RefResult r;
  std::vector<RefCandidate> feasible;
  Design d = s.base;
  std::uint64_t index = 0;
  // One loop per axis, nested by recursion: the last axis is the innermost loop.
  std::function<void(std::size_t)> loop = [&](std::size_t level) {
    if (level == s.axes.size()) {
      judge(s, d, index++, r, feasible);
      return;
    }
    for (double v : s.axes[level].values) {
      d.*s.axes[level].member = v;
      loop(level + 1);
    }
  };
  loop(0);
  std::sort(feasible.begin(), feasible.end(), [](const RefCandidate& a, const RefCandidate& b) {
    if (a.key != b.key) return a.key < b.key;
    return a.index < b.index;
  });
  if (feasible.size() > s.top) feasible.resize(s.top);
  r.best = std::move(feasible);
  return r;
}

// --- comparison ------------------------------------------------------------------------------

bool same_value(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

::testing::AssertionResult same_counts(const Counts& got, const RefCounts& want) {
  const std::uint64_t g[6] = {got.total,
                              got.feasible,
                              got.rejected(Verdict::ride_height),
                              got.rejected(Verdict::wheel_speed_match),
                              got.rejected(Verdict::limits),
                              got.rejected(Verdict::unreachable)};
  const std::uint64_t w[6] = {want.total,       want.feasible,
                              want.ride_height, want.wheel_speed_match,
                              want.limits,      want.unreachable};
  const char* names[6] = {"total",  "feasible",   "ride_height", "wheel_speed_match",
                          "limits", "unreachable"};
  for (int i = 0; i < 6; ++i) {
    if (g[i] != w[i]) {
      return ::testing::AssertionFailure() << names[i] << ": got " << g[i] << ", want " << w[i];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_candidate(const Candidate& got, const RefCandidate& want) {
  if (got.grid_index != want.index) {
    return ::testing::AssertionFailure()
           << "grid_index: got " << got.grid_index << ", want " << want.index;
  }
  for (const ParameterInfo& p : parameter_table()) {
    if (!(got.design.*p.member == want.design.*p.member)) {
      return ::testing::AssertionFailure()
             << std::setprecision(17) << p.name << ": got " << got.design.*p.member << ", want "
             << want.design.*p.member;
    }
  }
  for (const MetricInfo& mi : metric_table()) {
    if (!same_value(got.metrics[mi.metric], want.metrics[mi.metric])) {
      return ::testing::AssertionFailure()
             << std::setprecision(17) << mi.name << ": got " << got.metrics[mi.metric] << ", want "
             << want.metrics[mi.metric];
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_candidates(const std::vector<Candidate>& a,
                                           const std::vector<Candidate>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].rank != b[i].rank || a[i].grid_index != b[i].grid_index) {
      return ::testing::AssertionFailure() << "candidate " << i << ": grid index "
                                           << a[i].grid_index << " and " << b[i].grid_index;
    }
    for (std::size_t m = 0; m < kMetricCount; ++m) {
      if (!same_value(a[i].metrics.values[m], b[i].metrics.values[m])) {
        return ::testing::AssertionFailure() << "candidate " << i << ": metric " << m;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Study study_from(std::string_view text) { return load_study(parse_json_text(text, "sweep.json")); }

SweepResult sweep(const Study& study, unsigned jobs, std::size_t top, bool prune = true) {
  SweepOptions options;
  options.jobs = jobs;
  options.top = top;
  options.prune = prune;
  return run_sweep(study, options);
}

std::string trace(unsigned jobs, bool prune) {
  return "jobs = " + std::to_string(jobs) + (prune ? ", pruned" : ", every raw design");
}

// Runs the study through run_sweep, pruned and not, on 1 and 3 threads, and checks each run
// against the reference.
void expect_sweep_matches_reference(const RefStudy& s, const RefResult& want) {
  const Study study = study_from(s.json);
  ASSERT_EQ(study.top, s.top);
  for (const auto& [jobs, prune] :
       {std::pair{1u, true}, std::pair{3u, true}, std::pair{1u, false}, std::pair{3u, false}}) {
    SCOPED_TRACE(trace(jobs, prune));
    const SweepResult got = sweep(study, jobs, study.top, prune);
    EXPECT_FALSE(got.interrupted);
    EXPECT_TRUE(same_counts(got.counts, want.counts));
    const Counts& c = got.counts;
    EXPECT_EQ(c.total, c.feasible + c.rejected(Verdict::ride_height) +
                           c.rejected(Verdict::wheel_speed_match) + c.rejected(Verdict::limits) +
                           c.rejected(Verdict::unreachable));
    EXPECT_EQ(c.evaluated(), c.total);
    ASSERT_EQ(got.candidates.size(), want.best.size());
    for (std::size_t i = 0; i < want.best.size(); ++i) {
      EXPECT_EQ(got.candidates[i].rank, i + 1);
      EXPECT_TRUE(same_candidate(got.candidates[i], want.best[i]))
          << "rank " << i + 1 << std::setprecision(17) << ": objective got "
          << got.candidates[i].metrics[s.objective] << ", want " << want.best[i].objective;
    }
  }
}

// Ties within the reference's top: how many neighbours share an objective value exactly.
std::size_t tied_neighbours(const RefResult& r) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < r.best.size(); ++i) {
    if (r.best[i].objective == r.best[i - 1].objective) ++n;
  }
  return n;
}

// Neighbours in the reference's top whose objectives differ but tie at the rank key's precision.
std::size_t round_off_ties(const RefResult& r) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < r.best.size(); ++i) {
    if (r.best[i].key == r.best[i - 1].key && r.best[i].objective != r.best[i - 1].objective) ++n;
  }
  return n;
}

// --- the studies -----------------------------------------------------------------------------

// The spec author's question on a smaller grid: minimise time to 16 ft, level, synced, able to
// break traction.
RefStudy min_time_study() {
  RefStudy s;
  s.json = R"({
    "name": "min-time",
    "parameters": {
      "gearbox_reduction": [19],
      "front_motor_pulley_teeth": 30,
      "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
      "front_pulley_teeth": {"from": 16, "to": 28, "step": 2},
      "rear_pulley_teeth": {"from": 20, "to": 34, "step": 2},
      "front_wheel_diameter_in": {"from": 2, "to": 3.5, "step": 0.25},
      "rear_wheel_diameter_in": {"from": 2.5, "to": 4, "step": 0.25},
      "current_limit_a": [40, 60, 80]
    },
    "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": 5.0},
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.5, "tolerance_in": 0.0},
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "limits": [{"metric": "traction_ratio", "min": 1.0}]
    },
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "output": {"top": 15}
  })";
  s.base.gearbox_reduction = 19;
  s.base.front_motor_pulley_teeth = 30;
  s.axes = {{&Design::current_limit_a, {40, 60, 80}},
            {&Design::front_wheel_diameter_in, arithmetic(2, 0.25, 7)},
            {&Design::front_pulley_teeth, arithmetic(16, 2, 7)},
            {&Design::rear_wheel_diameter_in, arithmetic(2.5, 0.25, 7)},
            {&Design::rear_pulley_teeth, arithmetic(20, 2, 8)}};
  s.links = {{&Design::rear_motor_pulley_teeth, &Design::front_motor_pulley_teeth}};
  s.ride_offset_in = 0.5;
  s.max_mismatch_percent = 0.5;
  s.limits = {{Metric::traction_ratio, 1.0, std::nullopt}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 16 * kMetresPerFoot;
  s.top = 15;
  return s;
}

TEST(Sweep, MinimisingTimeWithRideHeightWheelSyncAndTractionMatchesNestedLoops) {
  const RefStudy s = min_time_study();
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 3u * 7 * 7 * 7 * 8);
  // Every kind of rejection happens, and more designs survive than are kept.
  ASSERT_GT(want.counts.ride_height, 0u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, MaximisingTopSpeedUnderTractionMatchesNestedLoops) {
  RefStudy s;
  s.json = R"({
    "name": "max-top-speed",
    "parameters": {
      "gearbox_reduction": [23, 15, 19],
      "front_wheel_diameter_in": {"from": 2, "to": 3, "step": 0.5},
      "rear_wheel_diameter_in": {"from": 2.5, "to": 4, "count": 4},
      "front_pulley_teeth": [18, 20, 22, 24],
      "rear_pulley_teeth": [24, 28, 32],
      "current_limit_a": {"from": 50, "to": 100, "step": 25}
    },
    "constraints": {
      "wheel_speed_match": {"max_mismatch_percent": 3},
      "limits": [{"metric": "traction_ratio", "min": 1.0},
                 {"metric": "stall_torque_nm", "max": 0.5},
                 {"metric": "k_sys_rear_m_per_rad", "max": 0.0035}]
    },
    "objective": {"maximize": "top_speed_mph"},
    "output": {"top": 12}
  })";
  s.axes = {{&Design::current_limit_a, {50, 75, 100}},
            {&Design::gearbox_reduction, {23, 15, 19}},
            {&Design::front_wheel_diameter_in, {2, 2.5, 3}},
            {&Design::front_pulley_teeth, {18, 20, 22, 24}},
            {&Design::rear_wheel_diameter_in, {2.5, 3, 3.5, 4}},
            {&Design::rear_pulley_teeth, {24, 28, 32}}};
  s.max_mismatch_percent = 3;
  s.limits = {{Metric::traction_ratio, 1.0, std::nullopt},
              {Metric::stall_torque_nm, std::nullopt, 0.5},
              {Metric::k_sys_rear_m_per_rad, std::nullopt, 0.0035}};
  s.objective = Metric::top_speed_mph;
  s.maximize = true;
  s.top = 12;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 1296u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  ASSERT_GT(want.best.front().objective, want.best.back().objective);
  // The same K_sys through other parts: top speeds one ulp apart, ranked by grid order.
  ASSERT_GT(round_off_ties(want), 0u);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, CalculatorKSysDifferenceCriterionMatchesNestedLoops) {
  RefStudy s;
  s.json = R"({
    "name": "k-difference",
    "parameters": {
      "front_wheel_diameter_in": [2, 2.5, 3],
      "rear_wheel_diameter_in": [2.5, 3, 3.5, 4],
      "front_pulley_teeth": {"from": 14, "to": 26, "step": 3},
      "rear_pulley_teeth": {"from": 20, "to": 36, "step": 4},
      "front_motor_pulley_teeth": [30, 24],
      "rear_motor_pulley_teeth": [30, 36]
    },
    "constraints": {
      "wheel_speed_match": {"max_k_sys_difference_m_per_rad": 1e-4},
      "limits": [{"metric": "wheel_speed_mismatch_percent", "max": 2.5}]
    },
    "objective": {"minimize": "time_to_distance_s", "distance_m": 5},
    "output": {"top": 20}
  })";
  s.axes = {{&Design::front_wheel_diameter_in, {2, 2.5, 3}},
            {&Design::front_pulley_teeth, arithmetic(14, 3, 5)},
            {&Design::front_motor_pulley_teeth, {30, 24}},
            {&Design::rear_wheel_diameter_in, {2.5, 3, 3.5, 4}},
            {&Design::rear_pulley_teeth, arithmetic(20, 4, 5)},
            {&Design::rear_motor_pulley_teeth, {30, 36}}};
  s.max_k_difference_m_per_rad = 1e-4;
  s.limits = {{Metric::wheel_speed_mismatch_percent, std::nullopt, 2.5}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 5;
  s.top = 20;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 1200u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.limits, 0u);  // synced to 1e-4 m/rad but more than 2.5 % apart
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, SameAsLinksAndUnsortedListsMatchNestedLoops) {
  RefStudy s;
  s.json = R"({
    "name": "links",
    "parameters": {
      "current_limit_a": [90, 50, 70],
      "gearbox_reduction": [23, 15, 19],
      "front_wheel_diameter_in": [3, 2.25, 2.75, 2.5],
      "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
      "front_pulley_teeth": [24, 18, 30, 20],
      "rear_pulley_teeth": {"same_as": "front_pulley_teeth"},
      "front_motor_pulley_teeth": [36, 24, 30],
      "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"}
    },
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0, "tolerance_in": 0},
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "limits": [{"metric": "traction_ratio", "min": 1.2}]
    },
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 10},
    "output": {"top": 25}
  })";
  s.axes = {{&Design::current_limit_a, {90, 50, 70}},
            {&Design::gearbox_reduction, {23, 15, 19}},
            {&Design::front_wheel_diameter_in, {3, 2.25, 2.75, 2.5}},
            {&Design::front_pulley_teeth, {24, 18, 30, 20}},
            {&Design::front_motor_pulley_teeth, {36, 24, 30}}};
  s.links = {{&Design::rear_wheel_diameter_in, &Design::front_wheel_diameter_in},
             {&Design::rear_pulley_teeth, &Design::front_pulley_teeth},
             {&Design::rear_motor_pulley_teeth, &Design::front_motor_pulley_teeth}};
  s.ride_offset_in = 0;
  s.max_mismatch_percent = 0.5;
  s.limits = {{Metric::traction_ratio, 1.2, std::nullopt}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 10 * kMetresPerFoot;
  s.top = 25;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 432u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  ASSERT_GT(round_off_ties(want), 0u);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, FrontBeltLinkedToTheRearBeltMatchesNestedLoops) {
  // The front pulleys take the rear ones' values: links from the front axle to the rear belt.
  RefStudy s;
  s.json = R"({
    "name": "front-follows-rear",
    "parameters": {
      "current_limit_a": [70, 100],
      "front_wheel_diameter_in": [2.5, 2, 3],
      "front_pulley_teeth": {"same_as": "rear_pulley_teeth"},
      "front_motor_pulley_teeth": {"same_as": "rear_motor_pulley_teeth"},
      "rear_wheel_diameter_in": [3.5, 3, 2.5, 4],
      "rear_pulley_teeth": [28, 20, 24, 32],
      "rear_motor_pulley_teeth": [30, 24]
    },
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.25, "tolerance_in": 0.0},
      "wheel_speed_match": {"max_mismatch_percent": 21},
      "limits": [{"metric": "k_sys_rear_m_per_rad", "max": 0.0025}]
    },
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 12},
    "output": {"top": 10}
  })";
  s.axes = {{&Design::current_limit_a, {70, 100}},
            {&Design::front_wheel_diameter_in, {2.5, 2, 3}},
            {&Design::rear_wheel_diameter_in, {3.5, 3, 2.5, 4}},
            {&Design::rear_pulley_teeth, {28, 20, 24, 32}},
            {&Design::rear_motor_pulley_teeth, {30, 24}}};
  s.links = {{&Design::front_pulley_teeth, &Design::rear_pulley_teeth},
             {&Design::front_motor_pulley_teeth, &Design::rear_motor_pulley_teeth}};
  s.ride_offset_in = 0.25;
  s.max_mismatch_percent = 21;  // K_rear / K_front = d_rear / d_front: 3/2.5 and 3.5/3 pass
  s.limits = {{Metric::k_sys_rear_m_per_rad, std::nullopt, 0.0025}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 12 * kMetresPerFoot;
  s.top = 10;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 192u);
  ASSERT_GT(want.counts.ride_height, 0u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, LimitsOnRearAxleMetricsSeeEachRearBelt) {
  // Five rear pulleys all within the 10 % match of the Table 5 front axle; the limits on
  // K_rear and on the mismatch keep only some of them.
  RefStudy s;
  s.json = R"({
    "name": "rear-limits",
    "parameters": {
      "current_limit_a": [60, 80, 100],
      "rear_pulley_teeth": [26, 27, 28, 29, 30]
    },
    "constraints": {
      "wheel_speed_match": {"max_mismatch_percent": 10},
      "limits": [{"metric": "k_sys_rear_m_per_rad", "max": 0.00255},
                 {"metric": "wheel_speed_mismatch_percent", "max": 5}]
    },
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "output": {"top": 5}
  })";
  s.axes = {{&Design::current_limit_a, {60, 80, 100}},
            {&Design::rear_pulley_teeth, {26, 27, 28, 29, 30}}};
  s.max_mismatch_percent = 10;
  s.limits = {{Metric::k_sys_rear_m_per_rad, std::nullopt, 0.00255},
              {Metric::wheel_speed_mismatch_percent, std::nullopt, 5}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 16 * kMetresPerFoot;
  s.top = 5;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 15u);
  ASSERT_EQ(want.counts.wheel_speed_match, 0u);
  ASSERT_EQ(want.counts.limits, 9u);  // 26 and 27 teeth (K_rear), 30 teeth (6.7 % mismatch)
  ASSERT_EQ(want.counts.feasible, 6u);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, ExactTiesInTheObjectiveAreRankedByGridIndex) {
  // The top speed depends on neither weight, friction nor current limit: 42 designs share each
  // top speed, and the 50 kept span two such groups.
  RefStudy s;
  s.json = R"({
    "name": "ties",
    "parameters": {
      "total_weight_lb": [30, 25],
      "friction_coefficient": [1.2, 0.8, 1.0],
      "current_limit_a": {"from": 40, "to": 100, "step": 10},
      "gearbox_reduction": [19, 15],
      "front_wheel_diameter_in": [2.5, 3, 2]
    },
    "objective": {"maximize": "top_speed_mph"},
    "output": {"top": 50}
  })";
  s.axes = {{&Design::total_weight_lb, {30, 25}},
            {&Design::friction_coefficient, {1.2, 0.8, 1.0}},
            {&Design::current_limit_a, arithmetic(40, 10, 7)},
            {&Design::gearbox_reduction, {19, 15}},
            {&Design::front_wheel_diameter_in, {2.5, 3, 2}}};
  s.objective = Metric::top_speed_mph;
  s.maximize = true;
  s.top = 50;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 252u);
  ASSERT_EQ(want.counts.feasible, 252u);
  ASSERT_EQ(tied_neighbours(want), 48u);  // 42 + 8, two groups
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, DesignsThatDoNotReachTheDistanceInTimeAreCountedUnreachable) {
  // 8 ft in 0.8 s is about what mu = 1 allows; rear wheel size does not change the motion, so
  // the times also come in tied pairs.
  RefStudy s;
  s.json = R"({
    "name": "unreachable",
    "parameters": {
      "current_limit_a": [30, 60, 90],
      "gearbox_reduction": {"from": 10, "to": 30, "step": 4},
      "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
      "rear_wheel_diameter_in": [3.5, 3]
    },
    "simulation": {"method": "exact", "total_time_s": 0.8},
    "constraints": {"limits": [{"metric": "traction_ratio", "min": 0.5}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 8},
    "output": {"top": 20}
  })";
  s.axes = {{&Design::current_limit_a, {30, 60, 90}},
            {&Design::gearbox_reduction, arithmetic(10, 4, 6)},
            {&Design::front_wheel_diameter_in, arithmetic(1.5, 0.5, 7)},
            {&Design::rear_wheel_diameter_in, {3.5, 3}}};
  s.simulation.total_time_s = 0.8;
  s.limits = {{Metric::traction_ratio, 0.5, std::nullopt}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 8 * kMetresPerFoot;
  s.top = 20;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 252u);
  ASSERT_GT(want.counts.unreachable, 0u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  ASSERT_GT(tied_neighbours(want), 0u);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, EulerMethodStudyMatchesNestedLoops) {
  RefStudy s;
  s.json = R"({
    "name": "euler",
    "parameters": {
      "current_limit_a": [60, 80, 100],
      "gearbox_reduction": [15, 19, 23],
      "front_wheel_diameter_in": [2, 2.5, 3],
      "rear_wheel_diameter_in": [3, 3.5, 4],
      "front_pulley_teeth": [18, 20, 22],
      "rear_pulley_teeth": [24, 28, 32]
    },
    "simulation": {"method": "euler", "time_step_s": 0.01, "total_time_s": 3.0},
    "constraints": {
      "ride_height": {"rear_radius_minus_front_radius_in": 0.5, "tolerance_in": 0.01},
      "wheel_speed_match": {"max_mismatch_percent": 5}
    },
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 12},
    "output": {"top": 10}
  })";
  s.axes = {
      {&Design::current_limit_a, {60, 80, 100}},       {&Design::gearbox_reduction, {15, 19, 23}},
      {&Design::front_wheel_diameter_in, {2, 2.5, 3}}, {&Design::front_pulley_teeth, {18, 20, 22}},
      {&Design::rear_wheel_diameter_in, {3, 3.5, 4}},  {&Design::rear_pulley_teeth, {24, 28, 32}}};
  s.simulation.method = Method::euler;
  s.simulation.time_step_s = 0.01;
  s.simulation.total_time_s = 3.0;
  s.ride_offset_in = 0.5;
  s.ride_tolerance_in = 0.01;
  s.max_mismatch_percent = 5;
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 12 * kMetresPerFoot;
  s.top = 10;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 729u);
  ASSERT_GT(want.counts.ride_height, 0u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, RearPulleyInertiaMakesTheRearBeltRatioChangeTheRanking) {
  // Two designs that differ only in the rear driven pulley: its inertia reflects to the motor
  // by (G R_b)^2 (spec eq. 44), so the 36-tooth pulley is lighter to spin up and wins.
  RefStudy s;
  s.json = R"({
    "name": "rear-inertia",
    "parameters": {"rear_pulley_teeth": [24, 36], "rear_pulley_inertia_kg_m2": 4e-4},
    "objective": {"minimize": "time_to_distance_s", "distance_m": 4},
    "output": {"top": 2}
  })";
  s.base.rear_pulley_inertia_kg_m2 = 4e-4;
  s.axes = {{&Design::rear_pulley_teeth, {24, 36}}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 4;
  s.top = 2;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.best.size(), 2u);
  ASSERT_EQ(want.best[0].index, 1u);
  ASSERT_LT(want.best[0].objective, want.best[1].objective);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, PulleyAndRotorInertiasMatchNestedLoops) {
  // With pulley inertias the equivalent inertia, so the motion, depends on both belts' ratios
  // (spec eq. 44), not on K_front alone.
  RefStudy s;
  s.json = R"({
    "name": "inertias",
    "parameters": {
      "current_limit_a": [60, 90],
      "front_wheel_diameter_in": [2.5, 3],
      "front_pulley_teeth": [20, 24],
      "rear_wheel_diameter_in": [3.5, 3],
      "rear_pulley_teeth": [24, 28, 32, 36],
      "rear_motor_pulley_teeth": [30, 26],
      "front_pulley_inertia_kg_m2": 1e-4,
      "rear_pulley_inertia_kg_m2": [4e-4, 1e-4],
      "rotor_inertia_kg_m2": 2e-6,
      "cog_from_rear_contact_in": 3,
      "cog_to_front_contact_in": 2
    },
    "constraints": {"wheel_speed_match": {"max_mismatch_percent": 25}},
    "objective": {"minimize": "time_to_distance_s", "distance_m": 4},
    "output": {"top": 30}
  })";
  s.base.front_pulley_inertia_kg_m2 = 1e-4;
  s.base.rotor_inertia_kg_m2 = 2e-6;
  s.base.cog_from_rear_contact_in = 3;
  s.base.cog_to_front_contact_in = 2;
  s.axes = {{&Design::current_limit_a, {60, 90}},
            {&Design::front_wheel_diameter_in, {2.5, 3}},
            {&Design::front_pulley_teeth, {20, 24}},
            {&Design::rear_wheel_diameter_in, {3.5, 3}},
            {&Design::rear_pulley_teeth, {24, 28, 32, 36}},
            {&Design::rear_motor_pulley_teeth, {30, 26}},
            {&Design::rear_pulley_inertia_kg_m2, {4e-4, 1e-4}}};
  s.max_mismatch_percent = 25;
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 4;
  s.top = 30;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 256u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, ShippedSweepStudyMatchesNestedLoops) {
  // About 1M designs on many chunks of the grid: the counts and the top 20 of the whole
  // shipped study, whatever the engine skips without evaluating.
  RefStudy s;
  std::ifstream in(std::string(DRIVESWEEP_STUDIES_DIR) + "/shear-force-sweep.json");
  ASSERT_TRUE(in.good());
  s.json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  s.base.gearbox_reduction = 19;
  s.base.front_motor_pulley_teeth = 30;
  s.axes = {{&Design::current_limit_a, arithmetic(40, 10, 7)},
            {&Design::front_wheel_diameter_in, arithmetic(1.5, 0.25, 13)},
            {&Design::front_pulley_teeth, arithmetic(12, 1, 29)},
            {&Design::rear_wheel_diameter_in, arithmetic(1.5, 0.25, 13)},
            {&Design::rear_pulley_teeth, arithmetic(12, 1, 29)}};
  s.links = {{&Design::rear_motor_pulley_teeth, &Design::front_motor_pulley_teeth}};
  s.ride_offset_in = 0.5;
  s.max_mismatch_percent = 0.5;
  s.limits = {{Metric::traction_ratio, 1.0, std::nullopt}};
  s.objective = Metric::time_to_distance_s;
  s.distance_m = 16 * kMetresPerFoot;
  s.top = 20;
  const RefResult want = reference_sweep(s);
  ASSERT_EQ(want.counts.total, 994903u);
  ASSERT_GT(want.counts.ride_height, 0u);
  ASSERT_GT(want.counts.wheel_speed_match, 0u);
  ASSERT_GT(want.counts.limits, 0u);
  ASSERT_GT(want.counts.feasible, s.top);
  expect_sweep_matches_reference(s, want);
}

TEST(Sweep, TopLargerThanTheFeasibleCountKeepsEveryFeasibleDesign) {
  RefStudy s = min_time_study();
  s.top = 1000000;
  const RefResult want = reference_sweep(s);
  ASSERT_LT(want.best.size(), s.top);
  const Study study = study_from(s.json);
  for (bool prune : {true, false}) {
    SCOPED_TRACE(trace(2, prune));
    const SweepResult got = sweep(study, 2, s.top, prune);
    EXPECT_TRUE(same_counts(got.counts, want.counts));
    ASSERT_EQ(got.candidates.size(), want.counts.feasible);
    for (std::size_t i = 0; i < want.best.size(); ++i) {
      EXPECT_TRUE(same_candidate(got.candidates[i], want.best[i])) << "rank " << i + 1;
    }
  }
}

TEST(Sweep, NothingFeasibleGivesNoCandidatesAndFullCounts) {
  const Study study = study_from(R"({
    "name": "impossible",
    "parameters": {"front_wheel_diameter_in": [2, 2.5], "rear_wheel_diameter_in": [2, 2.5]},
    "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 2}},
    "objective": {"maximize": "top_speed_mph"}
  })");
  for (bool prune : {true, false}) {
    SCOPED_TRACE(trace(2, prune));
    const SweepResult got = sweep(study, 2, 5, prune);
    EXPECT_TRUE(got.candidates.empty());
    EXPECT_EQ(got.counts.total, 4u);
    EXPECT_EQ(got.counts.feasible, 0u);
    EXPECT_EQ(got.counts.rejected(Verdict::ride_height), 4u);
    EXPECT_FALSE(got.interrupted);
  }
}

// --- threads, interruption and progress, on the shipped ~1M-design study --------------------

Study shipped_sweep() {
  return load_study_file(std::string(DRIVESWEEP_STUDIES_DIR) + "/shear-force-sweep.json");
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreadsOrOnPruning) {
  const Study study = shipped_sweep();
  const SweepResult one = sweep(study, 1, study.top);
  ASSERT_GE(one.counts.total, 100000u);
  ASSERT_GT(one.counts.feasible, study.top);
  ASSERT_EQ(one.candidates.size(), study.top);
  const std::string json_one = results_json(study, one, make_design_review(study, one));
  for (const auto& [jobs, prune] : {std::pair{2u, true}, std::pair{3u, true}, std::pair{8u, true},
                                    std::pair{1u, false}, std::pair{3u, false}}) {
    SCOPED_TRACE(trace(jobs, prune));
    const SweepResult many = sweep(study, jobs, study.top, prune);
    EXPECT_FALSE(many.interrupted);
    EXPECT_EQ(many.counts.total, one.counts.total);
    EXPECT_EQ(many.counts.feasible, one.counts.feasible);
    EXPECT_EQ(many.counts.by_verdict, one.counts.by_verdict);
    EXPECT_TRUE(same_candidates(many.candidates, one.candidates));
    EXPECT_EQ(results_json(study, many, make_design_review(study, many)), json_one);
  }
}

TEST(Sweep, StopSetBeforeTheRunInterruptsIt) {
  const Study study = shipped_sweep();
  const std::atomic<bool> stop{true};
  for (bool prune : {true, false}) {
    SCOPED_TRACE(trace(2, prune));
    SweepOptions options;
    options.jobs = 2;
    options.top = study.top;
    options.prune = prune;
    options.stop = &stop;
    const SweepResult r = run_sweep(study, options);
    EXPECT_TRUE(r.interrupted);
    EXPECT_LT(r.counts.evaluated(), r.counts.total);
    EXPECT_EQ(r.counts.total, std::uint64_t{7} * 13 * 29 * 13 * 29);
    EXPECT_LE(r.candidates.size(), r.counts.feasible);
  }
}

TEST(Sweep, StopSetDuringARunOfEveryRawDesignInterruptsIt) {
  // The progress callback's first call, made as the run starts, sets the stop; one thread then
  // stops after its first chunk of the ~1M raw designs.
  const Study study = shipped_sweep();
  std::atomic<bool> stop{false};
  SweepOptions options;
  options.jobs = 1;
  options.top = study.top;
  options.prune = false;
  options.stop = &stop;
  options.progress = [&](std::uint64_t) { stop = true; };
  const SweepResult r = run_sweep(study, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_LT(r.counts.evaluated(), r.counts.total);
  EXPECT_LE(r.candidates.size(), r.counts.feasible);
}

TEST(Sweep, StopNeverSetDoesNotInterrupt) {
  const Study study = study_from(min_time_study().json);
  const std::atomic<bool> stop{false};
  for (bool prune : {true, false}) {
    SCOPED_TRACE(trace(2, prune));
    SweepOptions options;
    options.jobs = 2;
    options.top = study.top;
    options.prune = prune;
    options.stop = &stop;
    const SweepResult r = run_sweep(study, options);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(r.counts.evaluated(), r.counts.total);
    EXPECT_TRUE(same_candidates(r.candidates, sweep(study, 2, study.top, prune).candidates));
  }
}

TEST(Sweep, ProgressNeverDecreasesAndEndsAtTheGridSize) {
  const Study study = study_from(min_time_study().json);
  for (bool prune : {true, false}) {
    SCOPED_TRACE(trace(2, prune));
    std::vector<std::uint64_t> seen;
    std::atomic<bool> stop{false};
    SweepOptions options;
    options.jobs = 2;
    options.top = study.top;
    options.prune = prune;
    options.stop = &stop;  // a progress that never reaches the end stops after ~10 s, not never
    options.progress = [&](std::uint64_t done) {
      seen.push_back(done);
      if (seen.size() >= 100) stop = true;
    };
    const SweepResult r = run_sweep(study, options);
    ASSERT_FALSE(seen.empty());
    EXPECT_LT(seen.size(), 100u);
    EXPECT_FALSE(r.interrupted);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), r.counts.total);
  }
}

}  // namespace
}  // namespace drivesweep
