// The constraint-aware pruned enumeration (src/sweep/pruned_plan.*) against the plain one: for
// every study below, run_sweep with prune = true and prune = false must give the same counts,
// field by field, the same ranking (grid indices, rank by rank) and byte-identical results.json
// and results.csv. top is 200 or more where ties are possible, so that tie-breaking by grid
// index and the order of near-equal designs are compared too. The pruned run is also repeated on
// three threads. Each study also says whether the pruned plan is used or the study falls back
// to the plain enumeration, so that an agreement is never the plain path agreeing with itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"
#include "sweep/pruned_plan.hpp"

namespace drivesweep {
namespace {

// --- studies --------------------------------------------------------------------------------

// A study file from the insides of its sections: by default the shipped sweep's question.
struct StudySpec {
  std::string parameters;
  std::string constraints{test::kShearForceConstraints};
  std::string objective{test::kFastestTo16Ft};
  std::string simulation{test::kExact5s};
  int top = 200;
  std::string model{};  // "physical", or the spec model when empty
};

std::string to_json(const StudySpec& s) {
  return test::StudyText{.name = "prune-check",
                         .model = s.model,
                         .parameters = s.parameters,
                         .simulation = s.simulation,
                         .constraints = s.constraints,
                         .objective = s.objective,
                         .search = R"("method": "grid")",
                         .top = s.top}
      .json();
}

Study study_of(const StudySpec& s) { return test::study_from(to_json(s), "prune-check.json"); }

// --- running and comparing ------------------------------------------------------------------

SweepResult sweep(const Study& study, bool prune, unsigned jobs,
                  const std::atomic<bool>* stop = nullptr) {
  SweepOptions options;
  options.jobs = jobs;
  options.top = study.top;
  options.prune = prune;
  options.stop = stop;
  return run_sweep(study, options);
}

bool plan_applies(const Study& study) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  return PrunedPlan::make(study, grid, evaluator).has_value();
}

std::string describe(const Counts& c) {
  std::ostringstream s;
  s << "total " << c.total << ", feasible " << c.feasible << ", ride_height "
    << c.rejected(Verdict::ride_height) << ", wheel_speed_match "
    << c.rejected(Verdict::wheel_speed_match) << ", limits " << c.rejected(Verdict::limits)
    << " (by limit";
  for (const std::uint64_t n : c.by_limit) s << " " << n;
  s << "), unreachable " << c.rejected(Verdict::unreachable);
  return s.str();
}

::testing::AssertionResult same_counts(const Counts& plain, const Counts& pruned) {
  const bool same =
      plain.total == pruned.total && plain.feasible == pruned.feasible &&
      plain.rejected(Verdict::ride_height) == pruned.rejected(Verdict::ride_height) &&
      plain.rejected(Verdict::wheel_speed_match) == pruned.rejected(Verdict::wheel_speed_match) &&
      plain.rejected(Verdict::limits) == pruned.rejected(Verdict::limits) &&
      plain.rejected(Verdict::unreachable) == pruned.rejected(Verdict::unreachable) &&
      plain.by_limit == pruned.by_limit;
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "counts differ\n  plain:  " << describe(plain) << "\n  pruned: " << describe(pruned);
}

::testing::AssertionResult same_ranking(const Study& study, const SweepResult& plain,
                                        const SweepResult& pruned) {
  const Metric objective = study.objective->metric;
  const std::size_t n = std::min(plain.candidates.size(), pruned.candidates.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Candidate& a = plain.candidates[i];
    const Candidate& b = pruned.candidates[i];
    if (a.rank != b.rank || a.grid_index != b.grid_index) {
      std::ostringstream s;
      s.precision(17);
      s << "rankings differ at rank " << i + 1 << ": plain has grid index " << a.grid_index << " ("
        << to_string(objective) << " " << a.metrics[objective] << "), pruned " << b.grid_index
        << " (" << b.metrics[objective] << ")";
      return ::testing::AssertionFailure() << s.str();
    }
  }
  if (plain.candidates.size() != pruned.candidates.size()) {
    return ::testing::AssertionFailure() << "plain ranks " << plain.candidates.size()
                                         << " designs, pruned " << pruned.candidates.size();
  }
  return ::testing::AssertionSuccess();
}

// Equal texts, or the first line where they differ.
::testing::AssertionResult same_text(std::string_view what, const std::string& plain,
                                     const std::string& pruned) {
  if (plain == pruned) return ::testing::AssertionSuccess();
  std::istringstream a(plain), b(pruned);
  std::string la, lb;
  std::size_t line = 0;
  while (true) {
    ++line;
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a || !more_b || la != lb) break;
  }
  return ::testing::AssertionFailure()
         << what << " differs from line " << line << "\n  plain:  " << la << "\n  pruned: " << lb;
}

enum class Plan { pruned, falls_back };

struct Agreement {
  SweepResult plain;
  SweepResult pruned;
};

// Runs the study both ways and expects the same results. Returns both runs for further checks.
Agreement expect_agreement(const Study& study, Plan plan) {
  EXPECT_EQ(plan_applies(study), plan == Plan::pruned)
      << (plan == Plan::pruned ? "the pruned plan was expected to serve this study"
                               : "this study was expected to fall back to the plain enumeration");
  EXPECT_LE(raw_grid_size(study), 200'000.0) << "too large for the plain enumeration in a test";
  Agreement r{sweep(study, false, 1), sweep(study, true, 1)};
  EXPECT_FALSE(r.plain.interrupted);
  EXPECT_FALSE(r.pruned.interrupted);
  EXPECT_TRUE(same_counts(r.plain.counts, r.pruned.counts));
  const Counts& c = r.pruned.counts;
  EXPECT_EQ(c.evaluated(), c.total) << describe(c);
  EXPECT_TRUE(same_ranking(study, r.plain, r.pruned));
  EXPECT_TRUE(same_text("results.json",
                        results_json(study, r.plain, make_design_review(study, r.plain)),
                        results_json(study, r.pruned, make_design_review(study, r.pruned))));
  EXPECT_TRUE(same_text("results.csv", results_csv(study, r.plain), results_csv(study, r.pruned)));
  const SweepResult threads = sweep(study, true, 3);
  EXPECT_TRUE(same_text("results.json (pruned, 3 threads)",
                        results_json(study, r.plain, make_design_review(study, r.plain)),
                        results_json(study, threads, make_design_review(study, threads))));
  return r;
}

// Neighbours in the ranking with exactly equal objective values (ties broken by grid index).
std::size_t exact_ties(const Study& study, const SweepResult& r) {
  const Metric m = study.objective->metric;
  std::size_t n = 0;
  for (std::size_t i = 1; i < r.candidates.size(); ++i) {
    if (r.candidates[i].metrics[m] == r.candidates[i - 1].metrics[m]) ++n;
  }
  return n;
}

// --- the studies, run both ways -------------------------------------------------------------

// A study, whether the pruned plan serves it, and what else its runs must show.
struct PruneCase {
  std::string name;
  StudySpec spec;
  Plan plan = Plan::pruned;
  void (*also)(const Study& study, const Agreement& r) = nullptr;
};

// studies/shear-force-sweep.json with coarser wheels and current: one motor pulley part for
// both belts (rear_motor_pulley_teeth same_as a fixed front one), both driven pulleys 12-40.
constexpr std::string_view kSweepStructure = R"(
    "gearbox_reduction": [19],
    "front_motor_pulley_teeth": 30,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "current_limit_a": {"from": 40, "to": 100, "step": 20})";

constexpr std::string_view kSameWheels = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 16, "to": 24, "step": 2},
    "rear_motor_pulley_teeth": {"from": 16, "to": 24, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.25},
    "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
    "current_limit_a": [50, 80])";

// The rear wheel follows battery_voltage_v, after the belts of these parameters.
constexpr std::string_view kWheelLinkedToTheVoltage = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": {"from": 12, "to": 24, "step": 2},
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.125},
    "rear_wheel_diameter_in": {"same_as": "battery_voltage_v"})";
constexpr std::string_view kLevelAndSynced = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5})";

constexpr std::string_view kBelts = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": [12, 16, 20, 24],
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 36, "step": 3},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.0, "step": 0.5},
    "current_limit_a": 70)";

// The rear pulley's inertia reflects through the rear belt, I / (G R_b)^2 (eq. 44 with the
// footnote's terms), so with rear_pulley_inertia_kg_m2 > 0 the equivalent inertia, and with it
// the acceleration and the time to distance, differ between the designs of one group (same outer
// parameters and wheels, other rear belt). The pruned plan computes the motion once per group.
// The smallest such study: two designs, one group, both within the 10 % wheel-speed window.
constexpr std::string_view kRearInertiaTwoDesigns = R"(
    "rear_pulley_inertia_kg_m2": 2e-4,
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": 24,
    "rear_motor_pulley_teeth": 12,
    "front_pulley_teeth": 24,
    "rear_pulley_teeth": [17, 18],
    "front_wheel_diameter_in": 2.0,
    "rear_wheel_diameter_in": 3.0)";

void some_feasible(const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 0u); }

void add_structure_cases(std::vector<PruneCase>& cases) {
  cases.push_back({"SweepStudyStructure",
                   {.parameters = std::string(kSweepStructure)},
                   Plan::pruned,
                   [](const Study& study, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.feasible, 50u);
                     EXPECT_GT(exact_ties(study, r.plain), 0u);  // the same K through other parts
                   }});
  // rear_motor_pulley_teeth follows a varying outer parameter: set per group.
  cases.push_back({"SweepStudyStructureWithVaryingMotorPulley", {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": [24, 30, 36],
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "current_limit_a": [40, 70, 100])"}});
  // Ties at the very top: only the first by grid index may be kept.
  cases.push_back(
      {"SweepStudyStructureTopOne", {.parameters = std::string(kSweepStructure), .top = 1}});
}

void add_link_cases(std::vector<PruneCase>& cases) {
  cases.push_back({"IndependentMotorPulleys",
                   {.parameters = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": {"from": 12, "to": 20, "step": 4},
    "rear_motor_pulley_teeth": {"from": 12, "to": 20, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 30, "step": 3},
    "rear_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.25},
    "current_limit_a": 80)"},
                   Plan::pruned,
                   some_feasible});
  // Only the rear motor pulley is left in the rear-belt group.
  cases.push_back({"RearPulleySameAsFrontPulley",
                   {.parameters = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": [14, 16, 18, 20],
    "rear_motor_pulley_teeth": {"from": 10, "to": 30, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "current_limit_a": 100)"},
                   Plan::pruned,
                   some_feasible});
  // Equal wheels are never 0.5 in apart: every design fails the ride height, counted only.
  cases.push_back({"RearWheelSameAsFrontFailsTheRideHeight",
                   {.parameters = std::string(kSameWheels)},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.rejected(Verdict::ride_height), r.plain.counts.total);
                     EXPECT_TRUE(r.plain.candidates.empty());
                   }});
  cases.push_back({"RearWheelSameAsFrontWithOffsetZero",
                   {.parameters = std::string(kSameWheels), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.0},
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.rejected(Verdict::ride_height), 0u);
                     EXPECT_GT(r.plain.counts.feasible, 200u);
                   }});
  // The rear wheel follows a fixed front wheel; only the belts vary.
  cases.push_back({"WheelLinkedToFixedParameter",
                   {.parameters = R"(
    "gearbox_reduction": [12, 19, 27],
    "front_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "rear_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": 2.5,
    "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
    "current_limit_a": [50, 80])",
                    .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0},
    "wheel_speed_match": {"max_mismatch_percent": 1})"}});
  // A wheel linked across the groups to a parameter that does not vary: a constant.
  cases.push_back({"WheelLinkedToFixedOuterParameter",
                   {.parameters = R"(
    "battery_voltage_v": 3.0,)" + std::string(kWheelLinkedToTheVoltage),
                    .constraints = std::string(kLevelAndSynced),
                    .objective = R"("maximize": "pushing_force_robot_n")"},
                   Plan::pruned,
                   some_feasible});
  cases.push_back({"WheelLinkedToVaryingOuterParameterFallsBack",
                   {.parameters = R"(
    "battery_voltage_v": [2.5, 3.0],)" +
                                  std::string(kWheelLinkedToTheVoltage),
                    .constraints = std::string(kLevelAndSynced),
                    .objective = R"("maximize": "pushing_force_robot_n")"},
                   Plan::falls_back});
  // A link inside the rear-belt group: the rear belt is always 1:1.
  cases.push_back({"RearMotorPulleySameAsRearPulley",
                   {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "rear_motor_pulley_teeth": {"same_as": "rear_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25})"},
                   Plan::pruned,
                   some_feasible});
  cases.push_back({"OuterParameterLinkedToRearOneFallsBack",
                   {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"same_as": "rear_motor_pulley_teeth"},
    "rear_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "current_limit_a": 90)"},
                   Plan::falls_back,
                   some_feasible});
  cases.push_back({"FrontPulleyLinkedToRearPulleyFallsBack",
                   {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 30, "step": 3},
    "rear_motor_pulley_teeth": {"from": 12, "to": 30, "step": 3},
    "front_pulley_teeth": {"same_as": "rear_pulley_teeth"},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25})"},
                   Plan::falls_back});
}

void add_axis_cases(std::vector<PruneCase>& cases) {
  cases.push_back({"UnsortedLists",
                   {.parameters = R"(
    "gearbox_reduction": [27, 5, 19, 12],
    "friction_coefficient": [1.1, 0.7],
    "front_motor_pulley_teeth": [20, 12, 16],
    "rear_motor_pulley_teeth": [16, 24, 12, 20],
    "front_pulley_teeth": [30, 12, 24, 18, 36, 15],
    "rear_pulley_teeth": [36, 18, 40, 12, 24, 30, 15, 20],
    "front_wheel_diameter_in": [2.5, 1.5, 3.0, 2.0, 3.5],
    "rear_wheel_diameter_in": [3.5, 2.5, 4.5, 2.0, 3.0, 4.0])"},
                   Plan::pruned,
                   some_feasible});
  // Linspace values carry round-off into the ride height; only the front wheel varies.
  cases.push_back({"LinspaceWheelsAndOnlyOneWheelVarying", {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 24, "step": 2},
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 3},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.2, "to": 2.7, "count": 16},
    "rear_wheel_diameter_in": 3.1)"}});
  cases.push_back({"LinspaceWheelsBothVarying", {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "front_wheel_diameter_in": {"from": 1.1, "to": 2.6, "count": 11},
    "rear_wheel_diameter_in": {"from": 2.1, "to": 3.6, "step": 0.1})"}});
  // Fixed rear belt: one design per group.
  cases.push_back({"NoRearBeltAxis", {.parameters = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "rear_motor_pulley_teeth": 18,
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": 24,
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.125},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.125})"}});
}

void add_constraint_cases(std::vector<PruneCase>& cases) {
  // Every rear-belt combination is visited; the mismatch still reported per design.
  cases.push_back({"NoWheelSpeedMatch",
                   {.parameters = std::string(kBelts), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.rejected(Verdict::wheel_speed_match), 0u);
                   }});
  cases.push_back({"NoRideHeight",
                   {.parameters = std::string(kBelts), .constraints = R"(
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.rejected(Verdict::ride_height), 0u);
                   }});
  cases.push_back({"NoGeometricConstraintAtAll",
                   {.parameters = R"(
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": [12, 18, 24],
    "rear_motor_pulley_teeth": [12, 16, 20, 24],
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.0, "step": 0.5})",
                    .constraints = R"("limits": [{"metric": "traction_ratio", "min": 1.0}])"}});
  for (const auto& [name, constraints] : {std::pair{"CalculatorKSysDifferenceCriterion", R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_k_sys_difference_m_per_rad": 1e-4})"},
                                          std::pair{"CalculatorKSysDifferenceWithTraction", R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_k_sys_difference_m_per_rad": 5e-6},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
                                          std::pair{"CalculatorKSysDifferenceZero", R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_k_sys_difference_m_per_rad": 0})"}}) {
    cases.push_back({name, {.parameters = std::string(kBelts), .constraints = constraints}});
  }
  // Diameters in 1/8 in steps: radii differ by multiples of 1/16 in = 0.0625 in. A tolerance
  // of 0.06 admits only the exact offset, 0.0625 (exactly representable) one step either side,
  // 0.07 the same, 0.2 three steps.
  for (const auto& [name, tolerance] : {std::pair{"0_06", 0.06}, std::pair{"0_0625", 0.0625},
                                        std::pair{"0_07", 0.07}, std::pair{"0_2", 0.2}}) {
    cases.push_back(
        {std::string("RideHeightTolerance") + name,
         {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.125},
    "rear_wheel_diameter_in": {"from": 2.0, "to": 3.5, "step": 0.125})",
          .constraints =
              R"("ride_height": {"rear_radius_minus_front_radius_in": 0.5, "tolerance_in": )" +
              std::to_string(tolerance) +
              R"(}, "wheel_speed_match": {"max_mismatch_percent": 0.5},
            "limits": [{"metric": "traction_ratio", "min": 1.0}])"}});
  }
  // 0 %: only designs whose K_rear equals K_front to the last bit; the window at its edge.
  cases.push_back({"TightMismatchOnlyExactMatches",
                   {.parameters = std::string(kSweepStructure), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.0},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.feasible, 0u);
                     EXPECT_GT(r.plain.counts.rejected(Verdict::wheel_speed_match), 0u);
                   }});
  cases.push_back(
      {"TightMismatchWithIndependentBelts", {.parameters = std::string(kBelts), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.0})"}});
  // 20 %: ratios like 20/25 sit exactly on the edge of the window (up to round-off).
  for (const auto& [name, pct] :
       {std::pair{"20", "20"}, std::pair{"25", "25"}, std::pair{"1e_13", "1e-13"},
        std::pair{"100", "100"}, std::pair{"250", "250"}}) {
    cases.push_back({std::string("LooseMismatch") + name,
                     {.parameters = std::string(kBelts),
                      .constraints = R"("ride_height": {"rear_radius_minus_front_radius_in": 0.5},
           "wheel_speed_match": {"max_mismatch_percent": )" +
                                     std::string(pct) + "}"}});
  }
  // The mismatch and K_rear differ design by design within a group: patched per design.
  cases.push_back({"LimitsOnRearDependentMetrics",
                   {.parameters = std::string(kBelts), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 3},
    "limits": [{"metric": "wheel_speed_mismatch_percent", "max": 1.0},
               {"metric": "k_sys_rear_m_per_rad", "min": 0.0012, "max": 0.0026}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.feasible, 0u);
                     EXPECT_GT(r.plain.counts.rejected(Verdict::limits), 0u);
                   }});
  cases.push_back({"LimitsOnRearDependentMetricsWithoutTheMatch",
                   {.parameters = std::string(kBelts), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "limits": [{"metric": "wheel_speed_mismatch_percent", "min": 0.5, "max": 4},
               {"metric": "traction_ratio", "min": 1.0}])"}});
}

void add_objective_cases(std::vector<PruneCase>& cases) {
  cases.push_back(
      {"MaximizeWheelSpeedMismatch",
       {.parameters = std::string(kBelts),
        .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2})",
        .objective = R"("maximize": "wheel_speed_mismatch_percent")"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 200u); }});
  for (const auto& [name, objective] :
       {std::pair{"MinimizeKSysRear", R"("minimize": "k_sys_rear_m_per_rad")"},
        std::pair{"MaximizeTopSpeed", R"("maximize": "top_speed_mph")"},
        std::pair{"MaximizeSpeedAtEnd", R"("maximize": "speed_at_end_mph")"},
        std::pair{"MinimizeTractionLimitedTime", R"("minimize": "traction_limited_time_s")"},
        std::pair{"MinimizeTimeTo2_5m",
                  R"("minimize": "time_to_distance_s", "distance_m": 2.5)"}}) {
    cases.push_back({name, {.parameters = std::string(kBelts), .objective = objective}});
  }
  // p and q give the normal loads; the front pulley and rotor inertias reflect through the
  // front belt and the gearbox only, which are outer parameters.
  cases.push_back({"NormalLoadsAndOuterInertias",
                   {.parameters = R"(
    "cog_from_rear_contact_in": 4.0,
    "cog_to_front_contact_in": 3.0,
    "front_pulley_inertia_kg_m2": 2e-5,
    "rotor_inertia_kg_m2": [0, 1e-6],
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": [12, 16, 20, 24],
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 2},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 36, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.0, "step": 0.5})",
                    .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2},
    "limits": [{"metric": "front_normal_load_n", "min": 10}])"}});
  // Plain: rear_pulley_teeth 18 (grid index 1) first, 1.51905 s, then 17 (index 0), 1.51954 s.
  cases.push_back({"RearPulleyInertiaRanking",
                   {.parameters = std::string(kRearInertiaTwoDesigns), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 10})"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     ASSERT_EQ(r.plain.candidates.size(), 2u);
                     EXPECT_EQ(r.plain.candidates[0].grid_index, 1u);
                     EXPECT_LT(r.plain.candidates[0].metrics[Metric::time_to_distance_s],
                               r.plain.candidates[1].metrics[Metric::time_to_distance_s]);
                   }});
  // max_accel_g is 0.98015 with 18 teeth and 0.97780 with 17: a limit between them keeps one.
  cases.push_back({"RearPulleyInertiaLimit",
                   {.parameters = std::string(kRearInertiaTwoDesigns), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 10},
    "limits": [{"metric": "max_accel_g", "min": 0.979}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.feasible, 1u);
                     EXPECT_EQ(r.plain.counts.rejected(Verdict::limits), 1u);
                   }});
  // The sweep study's structure with a rear pulley inertia.
  cases.push_back({"RearPulleyInertiaSweep",
                   {.parameters = R"(
    "rear_pulley_inertia_kg_m2": 2e-5,
    "gearbox_reduction": [19],
    "front_motor_pulley_teeth": 30,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "current_limit_a": {"from": 40, "to": 100, "step": 20})",
                    .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"}});
}

void add_simulation_cases(std::vector<PruneCase>& cases) {
  cases.push_back({"EulerWithCoarseStep",
                   {.parameters = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.25},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.0, "step": 0.25},
    "current_limit_a": 70)",
                    .simulation = R"("method": "euler", "time_step_s": 0.05, "total_time_s": 3)"}});
  cases.push_back({"ShortTotalTimeLeavesDesignsUnreachable",
                   {.parameters = std::string(kBelts),
                    .simulation = R"("method": "exact", "total_time_s": 1.5)"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.rejected(Verdict::unreachable), 0u);
                     EXPECT_GT(r.plain.counts.feasible, 0u);
                   }});
  cases.push_back({"ShortTotalTimeLeavesDesignsUnreachableByEuler",
                   {.parameters = std::string(kBelts),
                    .simulation = R"("method": "euler", "time_step_s": 0.04, "total_time_s": 1.5)"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.rejected(Verdict::unreachable), 0u);
                   }});
  cases.push_back({"VaryingGearboxAndFriction", {.parameters = R"(
    "gearbox_reduction": [5, 8.5, 12, 19, 27],
    "friction_coefficient": [0.6, 0.9, 1.2],
    "front_motor_pulley_teeth": [12, 18, 24],
    "rear_motor_pulley_teeth": {"from": 12, "to": 24, "step": 4},
    "front_pulley_teeth": {"from": 12, "to": 36, "step": 6},
    "rear_pulley_teeth": {"from": 12, "to": 36, "step": 4},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 2.0, "to": 4.0, "step": 0.5})"}});
}

// Runs: groups that differ only in the motion axes. The outer axes split into kinematic ones
// (gearbox, belts, and whatever a belt is linked to), which with the wheels decide the K_rear
// window, and motion ones, whose groups share it.
void add_motion_axis_cases(std::vector<PruneCase>& cases) {
  // In grid order the weight, friction and current limit come before the gearbox and the
  // belts, the rotor inertia after them: runs of 2 x 2 x 3 x 2 groups share a window.
  cases.push_back(
      {"MotionAxesBeforeAndAfterTheKinematicOnes",
       {.parameters = R"(
    "total_weight_lb": [25, 30],
    "friction_coefficient": [0.8, 1.1],
    "current_limit_a": [40, 70, 100],
    "gearbox_reduction": [12, 19],
    "front_motor_pulley_teeth": [16, 20],
    "rear_motor_pulley_teeth": [12, 18],
    "front_pulley_teeth": {"from": 12, "to": 36, "step": 6},
    "rear_pulley_teeth": {"from": 12, "to": 36, "step": 3},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.0, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 2.0, "to": 4.0, "step": 0.5},
    "rotor_inertia_kg_m2": [0, 2e-6])"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 50u); }});
  // One run holds groups with and without a rear pulley inertia: the motion is shared by the
  // designs of the ones without it and computed per design in the others.
  cases.push_back(
      {"RearPulleyInertiaAsAMotionAxis",
       {.parameters = R"(
    "current_limit_a": [50, 90],
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": 30,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 2.5, "to": 4.5, "step": 0.5},
    "rear_pulley_inertia_kg_m2": [0, 2e-5])",
        .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 20u); }});
  // The gearbox follows the current limit's values: the current limit sets the gearbox, so it
  // is a kinematic axis, and the window moves with it.
  cases.push_back(
      {"GearboxLinkedToAMotionTypeParameter",
       {.parameters = R"(
    "current_limit_a": [12, 19, 27],
    "friction_coefficient": [0.9, 1.2],
    "gearbox_reduction": {"same_as": "current_limit_a"},
    "front_motor_pulley_teeth": [24, 30],
    "rear_motor_pulley_teeth": 30,
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
    "front_wheel_diameter_in": {"from": 1.5, "to": 3.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 2.5, "to": 4.5, "step": 0.5})"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 20u); }});
  cases.push_back({"NothingFeasible",
                   {.parameters = std::string(kBelts), .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "top_speed_mph", "min": 1000}])"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_EQ(r.plain.counts.feasible, 0u);
                     EXPECT_GT(r.plain.counts.rejected(Verdict::limits), 0u);
                   }});
}

// The physical model (docs/physical-model.md): its parameters are motion axes, and its sprint
// metrics work as limits and as the objective. The spec robot's belts and wheels, coarser.
constexpr std::string_view kPhysicalBelts = R"(
    "gearbox_reduction": 19,
    "front_motor_pulley_teeth": 30,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.5},
    "motor_no_load_current_a": 1.5,
    "rolling_resistance_coefficient": 0.02,
    "motor_heat_capacity_j_per_k": 30,)";

void add_physical_cases(std::vector<PruneCase>& cases) {
  cases.push_back(
      {"PhysicalModelMotionAxes",
       {.parameters = std::string(kPhysicalBelts) + R"(
    "current_limit_a": 80,
    "motor_resistance_ohm": [0.03, 0.06],
    "battery_resistance_ohm": 0.04,
    "motors_per_side": [1, 2],
    "esc_battery_current_limit_a": [45, 90])",
        .model = "physical"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 20u); }});
  cases.push_back({"PhysicalModelPackAndHeatLimits",
                   {.parameters = std::string(kPhysicalBelts) + R"(
    "current_limit_a": [50, 90],
    "motor_resistance_ohm": 0.035,
    "battery_resistance_ohm": [0.015, 0.04],
    "motors_per_side": [1, 2])",
                    .constraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5, "tolerance_in": 0.0},
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "peak_battery_current_a", "max": 120},
               {"metric": "min_battery_voltage_v", "min": 19.2},
               {"metric": "sprint_motor_heat_j", "max": 60}])",
                    .model = "physical"},
                   Plan::pruned,
                   [](const Study&, const Agreement& r) {
                     EXPECT_GT(r.plain.counts.feasible, 0u);
                     EXPECT_GT(r.plain.counts.rejected(Verdict::limits), 0u);
                   }});
  cases.push_back(
      {"PhysicalModelLeastChargeByEuler",
       {.parameters = std::string(kPhysicalBelts) + R"(
    "current_limit_a": [50, 90],
    "motor_resistance_ohm": 0.035,
    "battery_resistance_ohm": 0.015,
    "motors_per_side": [1, 2])",
        .objective = R"("minimize": "sprint_charge_mah", "distance_ft": 16)",
        .simulation = R"("method": "euler", "time_step_s": 0.01, "total_time_s": 3)",
        .model = "physical"},
       Plan::pruned,
       [](const Study&, const Agreement& r) { EXPECT_GT(r.plain.counts.feasible, 5u); }});
}

std::vector<PruneCase> prune_cases() {
  std::vector<PruneCase> cases;
  add_structure_cases(cases);
  add_link_cases(cases);
  add_axis_cases(cases);
  add_constraint_cases(cases);
  add_objective_cases(cases);
  add_simulation_cases(cases);
  add_motion_axis_cases(cases);
  add_physical_cases(cases);
  return cases;
}

class PrunedSweepAgrees : public ::testing::TestWithParam<PruneCase> {};

TEST_P(PrunedSweepAgrees, WithThePlainEnumeration) {
  const PruneCase& c = GetParam();
  SCOPED_TRACE(to_json(c.spec));
  const Study study = study_of(c.spec);
  const Agreement r = expect_agreement(study, c.plan);
  if (c.also != nullptr) c.also(study, r);
}

INSTANTIATE_TEST_SUITE_P(Studies, PrunedSweepAgrees, ::testing::ValuesIn(prune_cases()),
                         [](const ::testing::TestParamInfo<PruneCase>& i) { return i.param.name; });

// --- interrupted ----------------------------------------------------------------------------

TEST(PrunedSweep, StopFlagSetBeforeTheRun) {
  const Study study = study_of({.parameters = std::string(kSweepStructure)});
  ASSERT_TRUE(plan_applies(study));
  const std::atomic<bool> stop{true};
  for (const unsigned jobs : {1u, 3u}) {
    SCOPED_TRACE(jobs);
    const SweepResult plain = sweep(study, false, jobs, &stop);
    const SweepResult pruned = sweep(study, true, jobs, &stop);
    EXPECT_TRUE(plain.interrupted);
    EXPECT_TRUE(pruned.interrupted);
    EXPECT_EQ(plain.counts.feasible, 0u);
    EXPECT_EQ(pruned.counts.feasible, 0u);
    EXPECT_TRUE(plain.candidates.empty());
    EXPECT_TRUE(pruned.candidates.empty());
    EXPECT_EQ(plain.counts.total, pruned.counts.total);
  }
}

TEST(PrunedSweep, StopFlagWithNothingToEnumerate) {
  // No wheel pair is level: the pruned plan counts every design arithmetically and has no group
  // to visit, so a stop before the run leaves it nothing undone. Whatever a path reports, a
  // result not marked interrupted must be the complete one.
  const Study study = study_of({.parameters = std::string(kSameWheels)});
  ASSERT_TRUE(plan_applies(study));
  const Agreement complete = expect_agreement(study, Plan::pruned);
  const std::atomic<bool> stop{true};
  for (const bool prune : {false, true}) {
    SCOPED_TRACE(prune ? "pruned" : "plain");
    const SweepResult r = sweep(study, prune, 2, &stop);
    if (!r.interrupted) {
      EXPECT_TRUE(same_counts(complete.plain.counts, r.counts));
      EXPECT_TRUE(
          same_text("results.json",
                    results_json(study, complete.plain, make_design_review(study, complete.plain)),
                    results_json(study, r, make_design_review(study, r))));
    }
  }
}

// --- a randomized property test -------------------------------------------------------------

// Random small studies from a fixed seed: random subsets of the axes (scalars, ranges, unsorted
// lists, linspaces, same_as links, parameters left out), random constraints, objective and
// simulation. Indices come from gen() % n, not from the standard distributions, so the studies
// are the same with any standard library.
class RandomStudies {
 public:
  explicit RandomStudies(std::uint32_t seed) : gen_(seed) {}

  // The next study whose raw grid has from min_designs to max_designs designs.
  std::string next(double min_designs, double max_designs) {
    while (true) {
      std::string text = draw().dump();
      const double size = raw_grid_size(test::study_from(text, "prune-check.json"));
      if (size >= min_designs && size <= max_designs) return text;
    }
  }

 private:
  using json = nlohmann::ordered_json;

  std::size_t below(std::size_t n) { return static_cast<std::size_t>(gen_() % n); }
  bool chance(std::size_t percent) { return below(100) < percent; }
  template <class T>
  T one_of(std::initializer_list<T> items) {
    return *(items.begin() + static_cast<std::ptrdiff_t>(below(items.size())));
  }
  // k distinct items of `pool` in random order.
  template <class T>
  json sample(std::vector<T> pool, std::size_t k) {
    for (std::size_t i = pool.size(); i > 1; --i) std::swap(pool[i - 1], pool[below(i)]);
    pool.resize(std::min(k, pool.size()));
    return json(pool);
  }

  json teeth() {
    switch (below(5)) {
      case 0:
        return 12 + static_cast<int>(below(25));
      case 1: {
        std::vector<int> pool;
        for (int t = 10; t <= 40; ++t) pool.push_back(t);
        return sample(pool, 3 + below(8));
      }
      default: {
        const int from = 10 + static_cast<int>(below(10));
        return {{"from", from},
                {"to", from + 6 + static_cast<int>(below(20))},
                {"step", 1 + static_cast<int>(below(3))}};
      }
    }
  }
  json wheel() {
    switch (below(6)) {
      case 0:
        return one_of({1.5, 2.0, 2.5, 3.0});
      case 1: {
        std::vector<double> pool;
        for (int i = 0; i <= 16; ++i) pool.push_back(1.5 + 0.125 * i);
        return sample(pool, 3 + below(8));
      }
      case 2: {
        const double from = one_of({1.2, 1.5, 1.75});
        return {{"from", from},
                {"to", from + one_of({0.5, 1.0, 1.5, 2.0})},
                {"count", 2 + static_cast<int>(below(9))}};
      }
      default: {
        const double from = one_of({1.5, 1.75, 2.0, 2.5});
        return {{"from", from},
                {"to", from + 0.125 * static_cast<double>(8 + below(17))},
                {"step", one_of({0.125, 0.25, 0.5})}};
      }
    }
  }

  json draw() {
    json p = json::object();
    if (chance(70)) {
      p["gearbox_reduction"] =
          chance(30) ? json(19) : sample<double>({5, 8.5, 12, 19, 27}, 1 + below(3));
    }
    if (chance(30)) p["friction_coefficient"] = sample<double>({0.6, 0.9, 1.1, 1.3}, 1 + below(3));
    if (chance(50)) {
      p["current_limit_a"] = chance(50) ? json(sample<double>({40, 60, 80, 100, 120}, 1 + below(3)))
                                        : json({{"from", 40}, {"to", 120}, {"step", 40}});
    }
    // Each pulley: its own values, a same_as link or left out (Table 5's value).
    const bool front_motor_from_rear = chance(8);
    if (!front_motor_from_rear && chance(90)) p["front_motor_pulley_teeth"] = teeth();
    if (chance(90)) p["front_pulley_teeth"] = teeth();
    if (chance(25)) {
      p["rear_pulley_teeth"] = {{"same_as", "front_pulley_teeth"}};
    } else if (chance(90)) {
      p["rear_pulley_teeth"] = teeth();
    }
    if (!front_motor_from_rear && chance(25)) {
      p["rear_motor_pulley_teeth"] = {{"same_as", "front_motor_pulley_teeth"}};
    } else if (chance(10)) {
      p["rear_motor_pulley_teeth"] = {{"same_as", "rear_pulley_teeth"}};
    } else {
      p["rear_motor_pulley_teeth"] = teeth();
    }
    if (front_motor_from_rear) {
      p["front_motor_pulley_teeth"] = {{"same_as", "rear_motor_pulley_teeth"}};
    }
    if (chance(90)) p["front_wheel_diameter_in"] = wheel();
    if (chance(15)) {
      p["rear_wheel_diameter_in"] = {{"same_as", "front_wheel_diameter_in"}};
    } else if (chance(90)) {
      p["rear_wheel_diameter_in"] = wheel();
    }

    json c = json::object();
    if (chance(75)) {
      c["ride_height"] = {{"rear_radius_minus_front_radius_in", one_of({0.0, 0.25, 0.5, 0.5})},
                          {"tolerance_in", one_of({0.0, 0.0, 0.06, 0.0625, 0.2})}};
    }
    if (chance(75)) {
      c["wheel_speed_match"] =
          chance(70) ? json({{"max_mismatch_percent", one_of({0.0, 0.5, 1.0, 2.0, 5.0, 20.0})}})
                     : json({{"max_k_sys_difference_m_per_rad", one_of({1e-4, 2e-5, 5e-6})}});
    }
    json limits = json::array();
    if (chance(40)) limits.push_back({{"metric", "traction_ratio"}, {"min", 1.0}});
    if (chance(20)) {
      limits.push_back({{"metric", "wheel_speed_mismatch_percent"}, {"max", one_of({0.1, 0.3})}});
    }
    if (chance(20)) {
      limits.push_back({{"metric", "k_sys_rear_m_per_rad"}, {one_of({"min", "max"}), 0.002}});
    }
    if (chance(15)) limits.push_back({{"metric", "top_speed_mph"}, {"max", 25}});
    if (!limits.empty()) c["limits"] = limits;

    json o;
    switch (below(7)) {
      case 0:
        o = {{"maximize", "top_speed_mph"}};
        break;
      case 1:
        o = {{"maximize", "wheel_speed_mismatch_percent"}};
        break;
      case 2:
        o = {{"minimize", "k_sys_rear_m_per_rad"}};
        break;
      case 3:
        o = {{"maximize", "speed_at_end_mph"}};
        break;
      case 4:
        o = {{"minimize", "time_to_distance_s"}, {"distance_m", 3}};
        break;
      default:
        o = {{"minimize", "time_to_distance_s"}, {"distance_ft", 16}};
        break;
    }
    json s = chance(70) ? json({{"method", "exact"}})
                        : json({{"method", "euler"}, {"time_step_s", one_of({0.01, 0.05})}});
    s["total_time_s"] = one_of({1.2, 2.0, 5.0, 5.0});

    json study = {{"name", "random"}, {"parameters", p}, {"simulation", s}};
    if (!c.empty()) study["constraints"] = c;
    study["objective"] = o;
    study["output"] = {{"top", one_of({200, 200, 50, 7})}};
    return study;
  }

  std::mt19937 gen_;
};

TEST(PrunedSweep, RandomStudiesAgree) {
  RandomStudies random(20240611u);
  std::size_t pruned = 0, with_feasible = 0;
  for (int i = 0; i < 30; ++i) {
    const std::string text = random.next(2'000, 150'000);
    SCOPED_TRACE("random study " + std::to_string(i) + ": " + text);
    const Study study = test::study_from(text, "prune-check.json");
    const bool applies = plan_applies(study);
    const Agreement r = expect_agreement(study, applies ? Plan::pruned : Plan::falls_back);
    if (applies) ++pruned;
    if (r.plain.counts.feasible > 0) ++with_feasible;
  }
  // The draw is meant to exercise the pruned plan, with something to rank.
  EXPECT_GE(pruned, 20u);
  EXPECT_GE(with_feasible, 10u);
}

}  // namespace
}  // namespace drivesweep
