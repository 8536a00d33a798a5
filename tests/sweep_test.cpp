// Tests of run_sweep. For each small study below, the expected counts and ranking come from a
// plain nested-loop evaluation written here: its own loops over the values each study lists,
// its own ride-height, wheel-speed and limit checks from the spec's formulas, its own count of
// the first constraint each design fails and its own ranking by (objective, grid order), the
// objective compared at the 40 significant bits evaluator.hpp documents (docs/study-format.md:
// round-off ties go to grid order). Only the metric values come from compute_metrics (tested
// elsewhere). Each study is written once, as C++ values; its study file is generated from them.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
#include "support/by_hand.hpp"
#include "support/paths.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;

// --- the reference: a study written out as C++ values, evaluated by nested loops -----------

// The shortest text that reads back as x.
std::string number(double x) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return std::string(buf, end);
}

// A parameter's values as the study file writes them, and the values themselves, counted out
// here (never read back from the loader).
struct RefValues {
  std::string json;
  std::vector<double> values;  // in the study's order
};

RefValues scalar(double x) { return {number(x), {x}}; }

RefValues list(std::vector<double> xs) {
  std::string json = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) json += (i == 0 ? "" : ", ") + number(xs[i]);
  return {json + "]", std::move(xs)};
}

// {"from", "to", "step"} holding the `count` values from + i step.
RefValues range(double from, double step, int count) {
  RefValues r{"", {}};
  for (int i = 0; i < count; ++i) r.values.push_back(from + i * step);
  r.json = R"({"from": )" + number(from) + R"(, "to": )" + number(r.values.back()) +
           R"(, "step": )" + number(step) + "}";
  return r;
}

// {"from", "to", "count"} and the values it spreads, written out by hand.
RefValues linspace(double from, double to, std::vector<double> values) {
  const std::string json = R"({"from": )" + number(from) + R"(, "to": )" + number(to) +
                           R"(, "count": )" + std::to_string(values.size()) + "}";
  return {json, std::move(values)};
}

struct RefParameter {
  const char* name;
  RefValues values;
};
struct RefLink {
  const char* target;
  const char* source;  // a parameter with values of its own
};
struct RefLimit {
  Metric metric;
  std::optional<double> min;
  std::optional<double> max;
};

struct RefStudy {
  std::string name{};
  // Outermost loop first: parameter_table order, the grid's (docs/study-format.md), so the last one
  // is the innermost loop. Parameters left out keep Table 5's value.
  std::vector<RefParameter> parameters{};
  std::vector<RefLink> links{};
  std::optional<double> ride_offset_in{};
  double ride_tolerance_in = 0;
  std::optional<double> max_mismatch_percent{};        // or, not both:
  std::optional<double> max_k_difference_m_per_rad{};  // the calculator's criterion
  std::vector<RefLimit> limits{};
  Metric objective = Metric::time_to_distance_s;
  bool maximize = false;
  std::optional<double> distance_ft{};  // written as "distance_ft"
  std::optional<double> distance_m{};   // written as "distance_m"
  SimulationSettings simulation{};
  std::size_t top = 20;
  std::string file{};  // when set, the (shipped) study file these values describe

  [[nodiscard]] std::optional<double> distance_in_metres() const {
    if (distance_ft) return *distance_ft * kFt;
    return distance_m;
  }

  // The study file these values make, or the file they describe.
  [[nodiscard]] Study load() const {
    if (!file.empty()) return load_study_file(file);
    return test::study_from(text(), "sweep.json");
  }

  [[nodiscard]] test::StudyText text() const {
    test::StudyText t{.name = name};
    for (const RefParameter& p : parameters) {
      t.parameters +=
          (t.parameters.empty() ? "\"" : ", \"") + std::string(p.name) + "\": " + p.values.json;
    }
    for (const RefLink& link : links) {
      t.parameters +=
          ", \"" + std::string(link.target) + R"(": {"same_as": ")" + link.source + "\"}";
    }
    t.simulation = R"("method": ")" + std::string(to_string(simulation.method)) +
                   R"(", "time_step_s": )" + number(simulation.time_step_s) +
                   R"(, "total_time_s": )" + number(simulation.total_time_s);
    std::vector<std::string> constraints;
    if (ride_offset_in) {
      constraints.push_back(R"("ride_height": {"rear_radius_minus_front_radius_in": )" +
                            number(*ride_offset_in) + R"(, "tolerance_in": )" +
                            number(ride_tolerance_in) + "}");
    }
    if (max_mismatch_percent) {
      constraints.push_back(R"("wheel_speed_match": {"max_mismatch_percent": )" +
                            number(*max_mismatch_percent) + "}");
    } else if (max_k_difference_m_per_rad) {
      constraints.push_back(R"("wheel_speed_match": {"max_k_sys_difference_m_per_rad": )" +
                            number(*max_k_difference_m_per_rad) + "}");
    }
    if (!limits.empty()) {
      std::string l = R"("limits": [)";
      for (std::size_t i = 0; i < limits.size(); ++i) {
        l += (i == 0 ? R"({"metric": ")" : R"(, {"metric": ")") +
             std::string(to_string(limits[i].metric)) + "\"";
        if (limits[i].min) l += R"(, "min": )" + number(*limits[i].min);
        if (limits[i].max) l += R"(, "max": )" + number(*limits[i].max);
        l += "}";
      }
      constraints.push_back(l + "]");
    }
    for (const std::string& c : constraints) {
      t.constraints += (t.constraints.empty() ? "" : ", ") + c;
    }
    t.objective = (maximize ? R"("maximize": ")" : R"("minimize": ")") +
                  std::string(to_string(objective)) + "\"";
    if (distance_ft) t.objective += R"(, "distance_ft": )" + number(*distance_ft);
    if (distance_m) t.objective += R"(, "distance_m": )" + number(*distance_m);
    t.top = static_cast<int>(top);
    return t;
  }
};

struct RefCounts {
  std::uint64_t total = 0, feasible = 0;
  std::uint64_t ride_height = 0, wheel_speed_match = 0, limits = 0, unreachable = 0;
  std::vector<std::uint64_t> by_limit;  // the first limit failed, per limit in the study's order
};
struct RefCandidate {
  std::uint64_t index;
  double objective;
  double key;            // smaller ranks first
  double secondary_key;  // a tie on key: the smaller wheel-speed mismatch, in units of 1e-9 %
  Design design;
  Metrics metrics;
};
struct RefResult {
  RefCounts counts;
  std::vector<RefCandidate> best;  // the top, best first
};

double Design::*member_of(const char* name) { return find_parameter(name)->member; }

void judge(const RefStudy& s, Design d, std::uint64_t index, RefResult& r,
           std::vector<RefCandidate>& feasible) {
  for (const RefLink& link : s.links) d.*member_of(link.target) = d.*member_of(link.source);
  ++r.counts.total;
  if (s.ride_offset_in) {
    const double tol = s.ride_tolerance_in > 0 ? s.ride_tolerance_in : 1e-9;
    const double rise = (d.rear_wheel_diameter_in - d.front_wheel_diameter_in) / 2;
    if (!(std::fabs(rise - *s.ride_offset_in) <= tol)) {
      ++r.counts.ride_height;
      return;
    }
  }
  const double kf = test::k_front_by_hand(d);
  const double kr = test::k_rear_by_hand(d);
  if (s.max_mismatch_percent && !(100 * std::fabs(kf - kr) / kf <= *s.max_mismatch_percent)) {
    ++r.counts.wheel_speed_match;
    return;
  }
  if (s.max_k_difference_m_per_rad && !(std::fabs(kf - kr) <= *s.max_k_difference_m_per_rad)) {
    ++r.counts.wheel_speed_match;
    return;
  }
  const Metrics m = compute_metrics(d, s.simulation, s.distance_in_metres());
  r.counts.by_limit.resize(s.limits.size());
  for (std::size_t i = 0; i < s.limits.size(); ++i) {
    const RefLimit& limit = s.limits[i];
    const double x = m[limit.metric];
    if (std::isnan(x) || (limit.min && x < *limit.min) || (limit.max && x > *limit.max)) {
      ++r.counts.limits;
      ++r.counts.by_limit[i];
      return;
    }
  }
  const double objective = m[s.objective];
  if (!std::isfinite(objective)) {
    ++r.counts.unreachable;
    return;
  }
  ++r.counts.feasible;
  const double key = test::rounded_to_40_bits(s.maximize ? -objective : objective);
  const double mismatch = 100 * std::fabs(kf - kr) / kf;
  feasible.push_back({index, objective, key, std::nearbyint(mismatch / 1e-9), d, m});
}

RefResult reference_sweep(const RefStudy& s) {
  RefResult r;
  std::vector<RefCandidate> feasible;
  Design d;  // Table 5
  std::uint64_t index = 0;
  // One loop per parameter, nested by recursion: the last one is the innermost loop.
  std::function<void(std::size_t)> loop = [&](std::size_t level) {
    if (level == s.parameters.size()) {
      judge(s, d, index++, r, feasible);
      return;
    }
    double Design::*member = member_of(s.parameters[level].name);
    for (double v : s.parameters[level].values.values) {
      d.*member = v;
      loop(level + 1);
    }
  };
  loop(0);
  std::sort(feasible.begin(), feasible.end(), [](const RefCandidate& a, const RefCandidate& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.secondary_key != b.secondary_key) return a.secondary_key < b.secondary_key;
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
  for (std::size_t i = 0; i < want.by_limit.size(); ++i) {
    if (i >= got.by_limit.size() || got.by_limit[i] != want.by_limit[i]) {
      return ::testing::AssertionFailure()
             << "limit " << i << ": got " << (i < got.by_limit.size() ? got.by_limit[i] : 0)
             << ", want " << want.by_limit[i];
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
  const Study study = s.load();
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
  return {.name = "min-time",
          .parameters = {{"current_limit_a", list({40, 60, 80})},
                         {"gearbox_reduction", list({19})},
                         {"front_wheel_diameter_in", range(2, 0.25, 7)},
                         {"front_pulley_teeth", range(16, 2, 7)},
                         {"front_motor_pulley_teeth", scalar(30)},
                         {"rear_wheel_diameter_in", range(2.5, 0.25, 7)},
                         {"rear_pulley_teeth", range(20, 2, 8)}},
          .links = {{"rear_motor_pulley_teeth", "front_motor_pulley_teeth"}},
          .ride_offset_in = 0.5,
          .max_mismatch_percent = 0.5,
          .limits = {{Metric::traction_ratio, 1.0, std::nullopt}},
          .distance_ft = 16,
          .top = 15};
}

// A study and what its reference run must show before run_sweep is compared with it, so that
// each comparison exercises what the study is there for.
struct ReferenceCase {
  const char* name;
  RefStudy (*study)();
  void (*check)(const RefStudy& s, const RefResult& want);
};

class SweepMatchesNestedLoops : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(SweepMatchesNestedLoops, CountsAndRanking) {
  const RefStudy s = GetParam().study();
  const RefResult want = reference_sweep(s);
  GetParam().check(s, want);
  if (HasFatalFailure()) return;
  expect_sweep_matches_reference(s, want);
}

const ReferenceCase kReferenceCases[] = {
    {"MinimisingTimeWithRideHeightWheelSyncAndTraction", min_time_study,
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 3u * 7 * 7 * 7 * 8);
       // Every kind of rejection happens, and more designs survive than are kept.
       ASSERT_GT(want.counts.ride_height, 0u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
     }},
    {"MaximisingTopSpeedUnderTraction",
     [] {
       return RefStudy{
           .name = "max-top-speed",
           .parameters = {{"current_limit_a", range(50, 25, 3)},
                          {"gearbox_reduction", list({23, 15, 19})},
                          {"front_wheel_diameter_in", range(2, 0.5, 3)},
                          {"front_pulley_teeth", list({18, 20, 22, 24})},
                          {"rear_wheel_diameter_in", linspace(2.5, 4, {2.5, 3, 3.5, 4})},
                          {"rear_pulley_teeth", list({24, 28, 32})}},
           .max_mismatch_percent = 3,
           .limits = {{Metric::traction_ratio, 1.0, std::nullopt},
                      {Metric::stall_torque_nm, std::nullopt, 0.5},
                      {Metric::k_sys_rear_m_per_rad, std::nullopt, 0.0035}},
           .objective = Metric::top_speed_mph,
           .maximize = true,
           .top = 12};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 1296u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
       ASSERT_GT(want.best.front().objective, want.best.back().objective);
       // The same K_sys through other parts: top speeds one ulp apart, ranked by grid order.
       ASSERT_GT(round_off_ties(want), 0u);
     }},
    {"CalculatorKSysDifferenceCriterion",
     [] {
       return RefStudy{.name = "k-difference",
                       .parameters = {{"front_wheel_diameter_in", list({2, 2.5, 3})},
                                      {"front_pulley_teeth", range(14, 3, 5)},
                                      {"front_motor_pulley_teeth", list({30, 24})},
                                      {"rear_wheel_diameter_in", list({2.5, 3, 3.5, 4})},
                                      {"rear_pulley_teeth", range(20, 4, 5)},
                                      {"rear_motor_pulley_teeth", list({30, 36})}},
                       .max_k_difference_m_per_rad = 1e-4,
                       .limits = {{Metric::wheel_speed_mismatch_percent, std::nullopt, 2.5}},
                       .distance_m = 5,
                       .top = 20};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 1200u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.limits, 0u);  // synced to 1e-4 m/rad but more than 2.5 % apart
       ASSERT_GT(want.counts.feasible, s.top);
     }},
    {"SameAsLinksAndUnsortedLists",
     [] {
       return RefStudy{.name = "links",
                       .parameters = {{"current_limit_a", list({90, 50, 70})},
                                      {"gearbox_reduction", list({23, 15, 19})},
                                      {"front_wheel_diameter_in", list({3, 2.25, 2.75, 2.5})},
                                      {"front_pulley_teeth", list({24, 18, 30, 20})},
                                      {"front_motor_pulley_teeth", list({36, 24, 30})}},
                       .links = {{"rear_wheel_diameter_in", "front_wheel_diameter_in"},
                                 {"rear_pulley_teeth", "front_pulley_teeth"},
                                 {"rear_motor_pulley_teeth", "front_motor_pulley_teeth"}},
                       .ride_offset_in = 0,
                       .max_mismatch_percent = 0.5,
                       .limits = {{Metric::traction_ratio, 1.2, std::nullopt}},
                       .distance_ft = 10,
                       .top = 25};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 432u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
       ASSERT_GT(round_off_ties(want), 0u);
     }},
    // The front pulleys take the rear ones' values: links from the front axle to the rear belt.
    {"FrontBeltLinkedToTheRearBelt",
     [] {
       return RefStudy{
           .name = "front-follows-rear",
           .parameters = {{"current_limit_a", list({70, 100})},
                          {"front_wheel_diameter_in", list({2.5, 2, 3})},
                          {"rear_wheel_diameter_in", list({3.5, 3, 2.5, 4})},
                          {"rear_pulley_teeth", list({28, 20, 24, 32})},
                          {"rear_motor_pulley_teeth", list({30, 24})}},
           .links = {{"front_pulley_teeth", "rear_pulley_teeth"},
                     {"front_motor_pulley_teeth", "rear_motor_pulley_teeth"}},
           .ride_offset_in = 0.25,
           .max_mismatch_percent = 21,  // K_rear / K_front = d_rear / d_front: 3/2.5, 3.5/3 pass
           .limits = {{Metric::k_sys_rear_m_per_rad, std::nullopt, 0.0025}},
           .distance_ft = 12,
           .top = 10};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 192u);
       ASSERT_GT(want.counts.ride_height, 0u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
     }},
    // Five rear pulleys all within the 10 % match of the Table 5 front axle; the limits on
    // K_rear and on the mismatch keep only some of them.
    {"LimitsOnRearAxleMetricsSeeEachRearBelt",
     [] {
       return RefStudy{.name = "rear-limits",
                       .parameters = {{"current_limit_a", list({60, 80, 100})},
                                      {"rear_pulley_teeth", list({26, 27, 28, 29, 30})}},
                       .max_mismatch_percent = 10,
                       .limits = {{Metric::k_sys_rear_m_per_rad, std::nullopt, 0.00255},
                                  {Metric::wheel_speed_mismatch_percent, std::nullopt, 5}},
                       .distance_ft = 16,
                       .top = 5};
     },
     [](const RefStudy&, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 15u);
       ASSERT_EQ(want.counts.wheel_speed_match, 0u);
       ASSERT_EQ(want.counts.limits, 9u);  // 26 and 27 teeth (K_rear), 30 teeth (6.7 % mismatch)
       ASSERT_EQ(want.counts.feasible, 6u);
     }},
    // The top speed depends on neither weight, friction nor current limit: 42 designs share
    // each top speed, and the 50 kept span two such groups.
    {"ExactTiesInTheObjectiveAreRankedByGridIndex",
     [] {
       return RefStudy{.name = "ties",
                       .parameters = {{"total_weight_lb", list({30, 25})},
                                      {"friction_coefficient", list({1.2, 0.8, 1.0})},
                                      {"current_limit_a", range(40, 10, 7)},
                                      {"gearbox_reduction", list({19, 15})},
                                      {"front_wheel_diameter_in", list({2.5, 3, 2})}},
                       .objective = Metric::top_speed_mph,
                       .maximize = true,
                       .top = 50};
     },
     [](const RefStudy&, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 252u);
       ASSERT_EQ(want.counts.feasible, 252u);
       ASSERT_EQ(tied_neighbours(want), 48u);  // 42 + 8, two groups
     }},
    // 8 ft in 0.8 s is about what mu = 1 allows; rear wheel size does not change the motion,
    // so the times also come in tied pairs.
    {"DesignsThatDoNotReachTheDistanceInTimeAreCountedUnreachable",
     [] {
       return RefStudy{.name = "unreachable",
                       .parameters = {{"current_limit_a", list({30, 60, 90})},
                                      {"gearbox_reduction", range(10, 4, 6)},
                                      {"front_wheel_diameter_in", range(1.5, 0.5, 7)},
                                      {"rear_wheel_diameter_in", list({3.5, 3})}},
                       .limits = {{Metric::traction_ratio, 0.5, std::nullopt}},
                       .distance_ft = 8,
                       .simulation = {.total_time_s = 0.8},
                       .top = 20};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 252u);
       ASSERT_GT(want.counts.unreachable, 0u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
       ASSERT_GT(tied_neighbours(want), 0u);
     }},
    {"EulerMethodStudy",
     [] {
       return RefStudy{.name = "euler",
                       .parameters = {{"current_limit_a", list({60, 80, 100})},
                                      {"gearbox_reduction", list({15, 19, 23})},
                                      {"front_wheel_diameter_in", list({2, 2.5, 3})},
                                      {"front_pulley_teeth", list({18, 20, 22})},
                                      {"rear_wheel_diameter_in", list({3, 3.5, 4})},
                                      {"rear_pulley_teeth", list({24, 28, 32})}},
                       .ride_offset_in = 0.5,
                       .ride_tolerance_in = 0.01,
                       .max_mismatch_percent = 5,
                       .distance_ft = 12,
                       .simulation = {Method::euler, 0.01, 3.0},
                       .top = 10};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 729u);
       ASSERT_GT(want.counts.ride_height, 0u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
     }},
    // Two designs that differ only in the rear driven pulley: its inertia reflects to the
    // motor by (G R_b)^2 (spec eq. 44), so the 36-tooth pulley is lighter to spin up and wins.
    {"RearPulleyInertiaMakesTheRearBeltRatioChangeTheRanking",
     [] {
       return RefStudy{.name = "rear-inertia",
                       .parameters = {{"rear_pulley_teeth", list({24, 36})},
                                      {"rear_pulley_inertia_kg_m2", scalar(4e-4)}},
                       .distance_m = 4,
                       .top = 2};
     },
     [](const RefStudy&, const RefResult& want) {
       ASSERT_EQ(want.best.size(), 2u);
       ASSERT_EQ(want.best[0].index, 1u);
       ASSERT_LT(want.best[0].objective, want.best[1].objective);
     }},
    // With pulley inertias the equivalent inertia, so the motion, depends on both belts'
    // ratios (spec eq. 44), not on K_front alone.
    {"PulleyAndRotorInertias",
     [] {
       return RefStudy{.name = "inertias",
                       .parameters = {{"current_limit_a", list({60, 90})},
                                      {"front_wheel_diameter_in", list({2.5, 3})},
                                      {"front_pulley_teeth", list({20, 24})},
                                      {"rear_wheel_diameter_in", list({3.5, 3})},
                                      {"rear_pulley_teeth", list({24, 28, 32, 36})},
                                      {"rear_motor_pulley_teeth", list({30, 26})},
                                      {"front_pulley_inertia_kg_m2", scalar(1e-4)},
                                      {"rear_pulley_inertia_kg_m2", list({4e-4, 1e-4})},
                                      {"rotor_inertia_kg_m2", scalar(2e-6)},
                                      {"cog_from_rear_contact_in", scalar(3)},
                                      {"cog_to_front_contact_in", scalar(2)}},
                       .max_mismatch_percent = 25,
                       .distance_m = 4,
                       .top = 30};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 256u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
     }},
    // About 1M designs on many chunks of the grid: the counts and the top 20 of the whole
    // shipped study, whatever the engine skips without evaluating.
    {"ShippedSweepStudy",
     [] {
       return RefStudy{.parameters = {{"current_limit_a", range(40, 10, 7)},
                                      {"gearbox_reduction", scalar(19)},
                                      {"front_wheel_diameter_in", range(1.5, 0.25, 13)},
                                      {"front_pulley_teeth", range(12, 1, 29)},
                                      {"front_motor_pulley_teeth", scalar(30)},
                                      {"rear_wheel_diameter_in", range(1.5, 0.25, 13)},
                                      {"rear_pulley_teeth", range(12, 1, 29)}},
                       .links = {{"rear_motor_pulley_teeth", "front_motor_pulley_teeth"}},
                       .ride_offset_in = 0.5,
                       .max_mismatch_percent = 0.5,
                       .limits = {{Metric::traction_ratio, 1.0, std::nullopt}},
                       .distance_ft = 16,
                       .top = 20,
                       .file = test::study_path("shear-force-sweep.json")};
     },
     [](const RefStudy& s, const RefResult& want) {
       ASSERT_EQ(want.counts.total, 994903u);
       ASSERT_GT(want.counts.ride_height, 0u);
       ASSERT_GT(want.counts.wheel_speed_match, 0u);
       ASSERT_GT(want.counts.limits, 0u);
       ASSERT_GT(want.counts.feasible, s.top);
     }},
};

INSTANTIATE_TEST_SUITE_P(Studies, SweepMatchesNestedLoops, ::testing::ValuesIn(kReferenceCases),
                         [](const ::testing::TestParamInfo<ReferenceCase>& i) {
                           return std::string(i.param.name);
                         });

// --- the same checks on the pruned sweep and on every raw design ----------------------------

class SweepEachWay : public ::testing::TestWithParam<bool> {
 protected:
  [[nodiscard]] bool prune() const { return GetParam(); }
  [[nodiscard]] SweepOptions options(const Study& study) const {
    SweepOptions o;
    o.jobs = 2;
    o.top = study.top;
    o.prune = prune();
    return o;
  }
};

INSTANTIATE_TEST_SUITE_P(PrunedAndPlain, SweepEachWay, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return std::string(i.param ? "pruned" : "every_raw_design");
                         });

TEST_P(SweepEachWay, TopLargerThanTheFeasibleCountKeepsEveryFeasibleDesign) {
  RefStudy s = min_time_study();
  s.top = 1000000;
  const RefResult want = reference_sweep(s);
  ASSERT_LT(want.best.size(), s.top);
  const Study study = s.load();
  const SweepResult got = sweep(study, 2, s.top, prune());
  EXPECT_TRUE(same_counts(got.counts, want.counts));
  ASSERT_EQ(got.candidates.size(), want.counts.feasible);
  for (std::size_t i = 0; i < want.best.size(); ++i) {
    EXPECT_TRUE(same_candidate(got.candidates[i], want.best[i])) << "rank " << i + 1;
  }
}

TEST_P(SweepEachWay, NothingFeasibleGivesNoCandidatesAndFullCounts) {
  const Study study = test::study_from(R"({
    "name": "impossible",
    "parameters": {"front_wheel_diameter_in": [2, 2.5], "rear_wheel_diameter_in": [2, 2.5]},
    "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 2}},
    "objective": {"maximize": "top_speed_mph"}
  })");
  const SweepResult got = sweep(study, 2, 5, prune());
  EXPECT_TRUE(got.candidates.empty());
  EXPECT_EQ(got.counts.total, 4u);
  EXPECT_EQ(got.counts.feasible, 0u);
  EXPECT_EQ(got.counts.rejected(Verdict::ride_height), 4u);
  EXPECT_FALSE(got.interrupted);
}

// --- threads, interruption and progress, on the shipped ~1M-design study --------------------

Study shipped_sweep() { return load_study_file(test::study_path("shear-force-sweep.json")); }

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

TEST_P(SweepEachWay, StopSetBeforeTheRunInterruptsIt) {
  const Study study = shipped_sweep();
  const std::atomic<bool> stop{true};
  SweepOptions o = options(study);
  o.stop = &stop;
  const SweepResult r = run_sweep(study, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_LT(r.counts.evaluated(), r.counts.total);
  EXPECT_EQ(r.counts.total, std::uint64_t{7} * 13 * 29 * 13 * 29);
  EXPECT_LE(r.candidates.size(), r.counts.feasible);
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
  options.progress = [&](const SweepProgress&) { stop = true; };
  const SweepResult r = run_sweep(study, options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_LT(r.counts.evaluated(), r.counts.total);
  EXPECT_LE(r.candidates.size(), r.counts.feasible);
}

TEST_P(SweepEachWay, StopNeverSetDoesNotInterrupt) {
  const Study study = min_time_study().load();
  const std::atomic<bool> stop{false};
  SweepOptions o = options(study);
  o.stop = &stop;
  const SweepResult r = run_sweep(study, o);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.counts.evaluated(), r.counts.total);
  EXPECT_TRUE(same_candidates(r.candidates, sweep(study, 2, study.top, prune()).candidates));
}

TEST_P(SweepEachWay, ProgressNeverDecreasesAndEndsAtTheGridSize) {
  const Study study = min_time_study().load();
  std::vector<std::uint64_t> seen;
  std::atomic<bool> stop{false};
  SweepOptions o = options(study);
  o.stop = &stop;  // a progress that never reaches the end stops after ~10 s, not never
  o.progress = [&](const SweepProgress& p) {
    seen.push_back(p.designs);
    if (seen.size() >= 100) stop = true;
  };
  const SweepResult r = run_sweep(study, o);
  ASSERT_FALSE(seen.empty());
  EXPECT_LT(seen.size(), 100u);
  EXPECT_FALSE(r.interrupted);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), r.counts.total);
}

TEST_P(SweepEachWay, WithProgressTheRunEndsWhenItsWorkDoesNotAtTheNextTick) {
  // A tick of a minute: a progress loop that slept between ticks would take a minute; waking on
  // the workers' end, the few-design run takes well under a second (30 s leaves a loaded
  // machine room).
  const Study study = min_time_study().load();
  SweepOptions o = options(study);
  o.progress_interval = std::chrono::minutes(1);
  std::size_t calls = 0;
  o.progress = [&](const SweepProgress&) { ++calls; };
  const auto start = std::chrono::steady_clock::now();
  const SweepResult r = run_sweep(study, o);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_FALSE(r.interrupted);
  EXPECT_GE(calls, 1u);
}

}  // namespace
}  // namespace drivesweep
