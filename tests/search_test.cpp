// Tests of the NLopt search (run_search). Expected values come from outside the code under
// test: the analytic optimum of the spec's model written out here (K* = tau_0 / (mu m g), from
// eqs. 60-68), and the grid search (run_sweep) as the reference for the buildable designs.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/search_report.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/search/search.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::relative_error;
using test::study_from;

SearchResult search(const Study& study, std::size_t top = 20) {
  SearchRunOptions o;
  o.top = top;
  return run_search(study, o);
}

SweepResult grid(const Study& study, std::size_t top = 20) {
  SweepOptions o;
  o.jobs = 2;
  o.top = top;
  return run_sweep(study, o);
}

// --- the analytic case ----------------------------------------------------------------------

// The spec's Table 5 robot with a continuous front wheel, the best top speed under traction.
constexpr const char* kTopSpeedUnderTraction = R"({
  "parameters": {"front_wheel_diameter_in": {"from": 2, "to": 10}},
  "constraints": {"limits": [{"metric": "traction_ratio", "min": 1.0}]},
  "objective": {"maximize": "top_speed_mph", "distance_ft": 16},
  "search": {"method": "nlopt", "seed": 7}
})";

// Top speed K omega_NL grows with K (eq. 72) and traction_ratio = tau_0 / (mu m g K) falls with
// it (eq. 68), so the best top speed under traction_ratio >= 1 is at K* = tau_0 / (mu m g).
TEST(NloptSearch, TopSpeedUnderTractionIsWhereStallTorqueMeetsTheTractionLimit) {
  const Study study = study_from(kTopSpeedUnderTraction);
  // Hand formulas, Table 5 values: eqs. (60), (61), (65)-(68), (72).
  const double pi = std::numbers::pi;
  const double stall_torque = 80.0 * 60.0 / (2 * pi * 1400.0) * 0.80;       // I k_t eta
  const double weight_per_side = 30.0 / 2 * 0.45359237 * 9.80665;           // m g
  const double k_star = stall_torque / (1.0 * weight_per_side);             // tau_0 / (mu m g)
  const double wheel_star_in = 2 * k_star * 19.0 * (20.0 / 30.0) / 0.0254;  // K = r / (G R_f)
  const double no_load = 1400.0 * 22.2 * 0.85 * 2 * pi / 60.0;              // omega_NL
  const double top_mph = k_star * no_load / 0.44704;

  const SearchResult r = search(study);
  ASSERT_FALSE(r.sweep.candidates.empty());
  const Candidate& best = r.sweep.candidates.front();
  EXPECT_LT(relative_error(best.design.front_wheel_diameter_in, wheel_star_in), 1e-6);
  EXPECT_LT(relative_error(best.metrics[Metric::top_speed_mph], top_mph), 1e-6);
  EXPECT_LT(relative_error(best.metrics[Metric::k_sys_front_m_per_rad], k_star), 1e-6);
  EXPECT_GE(best.metrics[Metric::traction_ratio], 1.0);  // re-checked feasible
  ASSERT_TRUE(r.optimizer.relaxed_optimum);
  EXPECT_LT(relative_error(r.optimizer.relaxed_optimum->objective, top_mph), 1e-6);
  EXPECT_EQ(r.optimizer.strategy, SearchStrategy::continuous);
  EXPECT_LT(r.optimizer.model_evaluations(), 1000u);
}

// --- the shipped studies, against the grid ----------------------------------------------------

struct Comparison {
  SweepResult grid;
  SearchResult search;
};

void expect_same_best(const Study& grid_study, const Study& nlopt_study, bool check_cost = true) {
  const SweepResult g = grid(grid_study);
  const SearchResult s = search(nlopt_study);
  ASSERT_FALSE(g.candidates.empty()) << grid_study.path;
  ASSERT_FALSE(s.sweep.candidates.empty()) << nlopt_study.path;
  const Metric m = grid_study.objective->metric;
  const double want = g.candidates.front().metrics[m];
  const double got = s.sweep.candidates.front().metrics[m];
  EXPECT_LT(relative_error(got, want), 1e-9) << nlopt_study.path << ": " << got << " vs " << want;
  // A discrete study's buildable search is exact: the same counts and the same ranking.
  EXPECT_EQ(s.sweep.counts.total, g.counts.total);
  EXPECT_EQ(s.sweep.counts.feasible, g.counts.feasible);
  EXPECT_EQ(s.sweep.counts.by_verdict, g.counts.by_verdict);
  ASSERT_EQ(s.sweep.candidates.size(), g.candidates.size());
  for (std::size_t i = 0; i < g.candidates.size(); ++i) {
    EXPECT_EQ(s.sweep.candidates[i].grid_index, g.candidates[i].grid_index) << "rank " << i + 1;
  }
  if (!check_cost) return;
  // Honest cost: every model evaluation (relaxation, buildable, re-checks) and every
  // geometric check, against 5 % of the raw grid.
  const double budget = 0.05 * static_cast<double>(g.counts.total);
  EXPECT_LE(static_cast<double>(s.optimizer.model_evaluations()), budget);
  EXPECT_LE(static_cast<double>(s.optimizer.designs_checked), budget);
  // The relaxed optimum is a bound on every buildable design.
  ASSERT_TRUE(s.optimizer.relaxed_optimum);
  const double bound = s.optimizer.relaxed_optimum->objective;
  if (grid_study.objective->maximize) {
    EXPECT_GE(bound, want * (1 - 1e-12));
  } else {
    EXPECT_LE(bound, want * (1 + 1e-12));
  }
}

// A shipped search and the shipped grid study it answers, with what the search study asks.
struct ShippedPair {
  const char* name;
  const char* grid;
  const char* search;
  void (*asks)(const Study& search);
};

class ShippedSearchMatchesTheGrid : public ::testing::TestWithParam<ShippedPair> {};

TEST_P(ShippedSearchMatchesTheGrid, BestDesignCountsAndRanking) {
  const Study g = load_study_file(test::study_path(GetParam().grid));
  const Study s = load_study_file(test::study_path(GetParam().search));
  GetParam().asks(s);
  if (HasFatalFailure()) return;
  expect_same_best(g, s);
}

INSTANTIATE_TEST_SUITE_P(
    Studies, ShippedSearchMatchesTheGrid,
    ::testing::Values(ShippedPair{"ShearForceMinimisingTimeToDistance", "shear-force-sweep.json",
                                  "shear-force-optimize.json",
                                  [](const Study& s) {
                                    ASSERT_EQ(s.search, SearchMethod::nlopt);
                                    ASSERT_FALSE(s.objective->maximize);
                                    ASSERT_EQ(s.objective->metric, Metric::time_to_distance_s);
                                  }},
                      ShippedPair{"TopSpeedMaximisedUnderTraction", "top-speed-under-traction.json",
                                  "top-speed-under-traction-optimize.json",
                                  [](const Study& s) {
                                    ASSERT_TRUE(s.objective->maximize);
                                    ASSERT_EQ(s.objective->metric, Metric::top_speed_mph);
                                    ASSERT_EQ(s.constraints.limits.size(), 1u);
                                    EXPECT_EQ(s.constraints.limits[0].metric,
                                              Metric::traction_ratio);
                                  }}),
    [](const ::testing::TestParamInfo<ShippedPair>& i) { return std::string(i.param.name); });

// Every shipped grid study (shear-force-wide.json, 1.4e11 designs, included), searched with
// "search": {"method": "nlopt"} instead. Studies of one design have nothing to optimise. The
// reference is run_sweep's pruned enumeration (about a second for the wide study).
TEST(NloptSearch, EveryShippedGridStudyAsASearchMatchesTheGrid) {
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::studies_dir())) {
    if (entry.path().extension() != ".json") continue;
    nlohmann::json j = nlohmann::json::parse(test::file_text(entry.path()));
    if (j.contains("search") && j["search"].value("method", "grid") != "grid") continue;
    // The search refuses part axes and a weight budget (cli.bad.parts_nlopt).
    if (j.contains("parts") ||
        j.value("constraints", nlohmann::json::object()).contains("weight")) {
      continue;
    }
    // An uncertain study's search is compared with the brute force in robust_search_test.cpp.
    if (j.contains("uncertainty")) continue;
    const Study g = load_study_file(entry.path());
    const double size = raw_grid_size(g);
    if (size <= 1 || size > 1e12 || !g.objective) continue;
    j["search"] = {{"method", "nlopt"}};
    j.erase("report");  // Pareto, sensitivity and plots need a grid run
    const Study s = study_from(j.dump(), entry.path().string());
    SCOPED_TRACE(entry.path().string());
    expect_same_best(g, s);
    ++compared;
  }
  EXPECT_GE(compared, 4);  // shear-force-sweep, top-speed-under-traction, shear-force-wide,
                           // physical-sweep
}

// The lookups (ride height, rear belt) and the shared front-axle evaluations must agree with
// the plain grid on every shape of study, not only the shipped ones: links, tolerances, the
// front wheel as the looked-up one, both rear-belt axes, inertias, other objectives.
struct Variant {
  const char* name;
  const char* body;  // parameters, constraints and objective
};

class NloptSearchVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(NloptSearchVariants, MatchTheGrid) {
  const std::string body = GetParam().body;
  const Study g = study_from("{" + body + R"(, "search": {"method": "grid"}})", "grid.json");
  const Study s = study_from("{" + body + R"(, "search": {"method": "nlopt"}})", "nlopt.json");
  expect_same_best(g, s, false);
  const SweepResult reference = grid(g);
  EXPECT_GT(reference.counts.feasible, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shapes, NloptSearchVariants,
                         ::testing::Values(Variant{"ride_height_tolerance", R"(
          "parameters": {"front_wheel_diameter_in": {"from": 1.5, "to": 4, "step": 0.125},
                         "rear_wheel_diameter_in": {"from": 1.5, "to": 5, "step": 0.125},
                         "front_pulley_teeth": {"from": 12, "to": 30, "step": 1},
                         "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1}},
          "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5,
                                          "tolerance_in": 0.07},
                          "wheel_speed_match": {"max_mismatch_percent": 1.5}},
          "objective": {"minimize": "time_to_distance_s", "distance_ft": 16})"},
                                           Variant{"then_breaks_ties", R"(
          "parameters": {"front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "front_wheel_diameter_in": [2, 2.5, 3],
                         "rear_wheel_diameter_in": [2.5, 3, 3.5],
                         "current_limit_a": [40, 60, 80]},
          "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
                          "wheel_speed_match": {"max_mismatch_percent": 0.5}},
          "objective": {"maximize": "pushing_force_robot_n", "distance_ft": 16,
                        "then": {"minimize": "time_to_distance_s"}})"},
                                           Variant{"front_wheel_looked_up", R"(
          "parameters": {"front_wheel_diameter_in": [3.5, 1.5, 2.5, 2, 3],
                         "rear_pulley_teeth": {"from": 20, "to": 36, "step": 1},
                         "current_limit_a": [60, 90]},
          "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
                          "wheel_speed_match": {"max_mismatch_percent": 0.5}},
          "objective": {"maximize": "top_speed_mph", "distance_ft": 16})"},
                                           Variant{"both_belt_axes_and_k_difference", R"(
          "parameters": {"gearbox_reduction": [12, 19, 5],
                         "front_motor_pulley_teeth": {"from": 12, "to": 30, "step": 2},
                         "rear_motor_pulley_teeth": {"from": 12, "to": 30, "step": 1},
                         "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
                         "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "front_wheel_diameter_in": {"from": 2, "to": 3, "step": 0.5},
                         "rear_wheel_diameter_in": {"from": 3, "to": 4, "step": 0.5}},
          "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
                          "wheel_speed_match": {"max_k_sys_difference_m_per_rad": 1e-4},
                          "limits": [{"metric": "traction_ratio", "min": 1},
                                     {"metric": "top_speed_mph", "max": 30}]},
          "objective": {"minimize": "time_to_distance_s", "distance_ft": 12})"},
                                           Variant{"rear_pulley_inertia", R"(
          "parameters": {"front_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "rear_pulley_inertia_kg_m2": 2e-4, "front_pulley_inertia_kg_m2": 1e-4,
                         "rotor_inertia_kg_m2": 1e-6},
          "constraints": {"wheel_speed_match": {"max_mismatch_percent": 3}},
          "objective": {"minimize": "time_to_distance_s", "distance_ft": 16})"},
                                           Variant{"front_pulley_linked_to_rear_pulley", R"(
          "parameters": {"front_pulley_teeth": {"same_as": "rear_pulley_teeth"},
                         "rear_pulley_teeth": {"from": 12, "to": 40, "step": 1},
                         "front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.25},
                         "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.25},
                         "current_limit_a": [50, 80]},
          "constraints": {"wheel_speed_match": {"max_mismatch_percent": 0.5},
                          "limits": [{"metric": "traction_ratio", "min": 1}]},
          "objective": {"maximize": "pushing_force_robot_n", "distance_ft": 16})"},
                                           Variant{"unreachable_designs", R"(
          "parameters": {"front_wheel_diameter_in": {"from": 1, "to": 6, "step": 0.5},
                         "current_limit_a": [5, 10, 40]},
          "simulation": {"method": "exact", "total_time_s": 1.0},
          "objective": {"minimize": "time_to_distance_s", "distance_ft": 8})"}),
                         [](const ::testing::TestParamInfo<Variant>& i) {
                           return std::string(i.param.name);
                         });

// --- a study with continuous and discrete axes ----------------------------------------------

constexpr const char* kMixed = R"({
  "parameters": {
    "front_pulley_teeth": {"from": 14, "to": 22, "step": 1},
    "rear_pulley_teeth": {"from": 24, "to": 32, "step": 1},
    "front_wheel_diameter_in": %WHEEL%,
    "current_limit_a": [60, 100]
  },
  "constraints": {
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}]
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  %SEARCH%
})";

std::string mixed(const std::string& wheel, const std::string& search) {
  std::string s = kMixed;
  s.replace(s.find("%WHEEL%"), 7, wheel);
  s.replace(s.find("%SEARCH%"), 8, search);
  return s;
}

// The continuous wheel is optimised for each pulley pair and current limit: the best
// buildable design is at least as good as a 0.001 in grid of wheels, and close to it.
TEST(NloptSearch, AContinuousWheelBeatsAFineGridOfWheels) {
  const Study fine = study_from(
      mixed(R"({"from": 1.5, "to": 3.5, "step": 0.001})", R"("search": {"method": "grid"})"));
  const Study s = study_from(mixed(R"({"from": 1.5, "to": 3.5})",
                                   R"("search": {"method": "nlopt", "max_evaluations": 1000000})"));
  const SweepResult g = grid(fine, 1);
  const SearchResult r = search(s, 5);
  ASSERT_FALSE(g.candidates.empty());
  ASSERT_FALSE(r.sweep.candidates.empty());
  const double want = g.candidates.front().metrics[Metric::time_to_distance_s];
  const double got = r.sweep.candidates.front().metrics[Metric::time_to_distance_s];
  EXPECT_LE(got, want * (1 + 1e-9));
  EXPECT_LT(relative_error(got, want), 1e-4);
  EXPECT_EQ(r.optimizer.strategy, SearchStrategy::mixed);
  EXPECT_EQ(r.sweep.counts.total, 9u * 9u * 2u);  // one judgement per discrete combination
  EXPECT_EQ(r.sweep.counts.evaluated(), r.sweep.counts.total);
  ASSERT_TRUE(r.optimizer.relaxed_optimum);
  EXPECT_LE(r.optimizer.relaxed_optimum->objective, got);
}

// max_evaluations is the whole search's budget: the relaxation runs and the 162 runs on the
// continuous wheel, one per combination, together evaluate the model at most that often (the
// problems' own compute_metrics counts, apart from the budget's). Per run, they spent hundreds
// of times more.
TEST(NloptSearch, MaxEvaluationsIsTheWholeSearchsBudget) {
  const Study s = study_from(mixed(R"({"from": 1.5, "to": 3.5})",
                                   R"("search": {"method": "nlopt", "max_evaluations": 3000})"));
  const SearchResult r = search(s);
  const OptimizerReport& o = r.optimizer;
  EXPECT_LE(o.relaxation_evaluations + o.buildable_evaluations, 3000u);
  EXPECT_EQ(o.budget, 3000u);
  EXPECT_EQ(o.budget_spent, 3000u);
  EXPECT_TRUE(o.budget_reached());
  EXPECT_TRUE(o.buildable_cut_short);
  EXPECT_LT(r.sweep.counts.evaluated(), r.sweep.counts.total);  // stopped where it was spent
  EXPECT_FALSE(r.sweep.interrupted);
  std::uint64_t relaxation_spent = 0;
  for (const RunRecord& run : o.relaxation_runs) {
    relaxation_spent += static_cast<std::uint64_t>(run.summary.evaluations);
  }
  EXPECT_LE(relaxation_spent, 3000u);
  EXPECT_GT(o.combination_terminations[static_cast<std::size_t>(Termination::budget_reached)], 0u);
  const nlohmann::json j =
      nlohmann::json::parse(search_results_json(s, r, make_design_review(s, r.sweep)));
  EXPECT_EQ(j["optimizer"]["max_evaluations"], 3000);
  EXPECT_EQ(j["optimizer"]["evaluations_spent"], 3000);
  EXPECT_EQ(j["optimizer"]["budget_reached"], true);
}

// The progress observer hears of every evaluation spent, and the best feasible objective it
// sees at the end is the best design's.
TEST(NloptSearch, TheProgressObserverSeesEveryEvaluationAndTheBestSoFar) {
  const Study s = study_from(kTopSpeedUnderTraction);
  std::uint64_t calls = 0, last_spent = 0;
  std::optional<double> best;
  SearchRunOptions options;
  options.progress = [&](const EvaluationBudget& b) {
    ++calls;
    last_spent = b.spent();
    best = b.best();
  };
  const SearchResult r = run_search(s, options);
  EXPECT_EQ(calls, r.optimizer.budget_spent);
  EXPECT_EQ(last_spent, r.optimizer.budget_spent);
  ASSERT_TRUE(best);
  ASSERT_FALSE(r.sweep.candidates.empty());
  // The observer runs before the evaluation it counts: the last one's point may not be in yet.
  EXPECT_LE(*best, r.sweep.candidates.front().metrics[Metric::top_speed_mph]);
  EXPECT_GT(*best, 0.999 * r.sweep.candidates.front().metrics[Metric::top_speed_mph]);
}

// A discrete study's buildable enumeration, which spends no NLopt evaluation, reports its own
// progress before the first evaluation: the combinations built, every 256, of those of its free
// axes. shear-force-optimize.json's rear wheel follows from the front by the ride height and its
// rear pulley from the belt lookup, so they are 29 front pulleys x 13 front wheels x 7 current
// limits = 2639.
TEST(NloptSearch, TheBuildableEnumerationReportsItsProgressBeforeTheEvaluations) {
  const Study s = load_study_file(test::study_path("shear-force-optimize.json"));
  std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;
  std::uint64_t calls_before_first_evaluation = 0;
  bool evaluated = false;
  SearchRunOptions options;
  options.enumeration_progress = [&](std::uint64_t built, std::uint64_t total) {
    calls.emplace_back(built, total);
  };
  options.progress = [&](const EvaluationBudget&) {
    if (!evaluated) calls_before_first_evaluation = calls.size();
    evaluated = true;
  };
  const SearchResult r = run_search(s, options);
  ASSERT_EQ(r.optimizer.strategy, SearchStrategy::discrete);
  ASSERT_EQ(calls.size(), 11u);  // 0, 256, ..., 2560
  EXPECT_EQ(calls_before_first_evaluation, calls.size());
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, 256u * i);
    EXPECT_EQ(calls[i].second, 29u * 13u * 7u);
  }
}

// --- determinism, interruption, infeasibility -------------------------------------------------

TEST(NloptSearch, TheSameSeedGivesByteIdenticalResultsJson) {
  const Study s = load_study_file(test::study_path("top-speed-under-traction-optimize.json"));
  auto results_json_of = [](const Study& study) {
    const SearchResult r = search(study);
    return search_results_json(study, r, make_design_review(study, r.sweep));
  };
  EXPECT_EQ(results_json_of(s), results_json_of(s));
  const Study m = study_from(mixed(R"({"from": 1.5, "to": 3.5})",
                                   R"("search": {"method": "nlopt", "algorithm": "GN_ISRES",
                                        "max_evaluations": 300, "seed": 5})"));
  EXPECT_EQ(results_json_of(m), results_json_of(m));
}

TEST(NloptSearch, AStopRequestEndsTheSearchMarkedInterrupted) {
  const Study s = load_study_file(test::study_path("shear-force-optimize.json"));
  std::atomic<bool> stop{true};
  SearchRunOptions o;
  o.stop = &stop;
  const SearchResult r = run_search(s, o);
  EXPECT_TRUE(r.sweep.interrupted);
  EXPECT_LT(r.sweep.counts.evaluated(), r.sweep.counts.total);
  const auto j = nlohmann::json::parse(search_results_json(s, r, make_design_review(s, r.sweep)));
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_TRUE(j["optimizer"]["interrupted"].get<bool>());

  const Study c = study_from(R"({
    "parameters": {"front_wheel_diameter_in": {"from": 2, "to": 10}},
    "objective": {"maximize": "top_speed_mph", "distance_ft": 16},
    "search": {"method": "nlopt"}
  })");
  const SearchResult rc = run_search(c, o);
  EXPECT_TRUE(rc.sweep.interrupted);
  ASSERT_FALSE(rc.optimizer.relaxation_runs.empty());
  EXPECT_EQ(rc.optimizer.relaxation_runs.front().summary.termination, Termination::forced_stop);
}

// No gearbox in [15, 19] reaches 1000 mph: the limit binds, and the closest point is the top
// speed at G = 15 (eq. 72 by hand), the most the relaxation can reach.
TEST(NloptSearch, AnInfeasibleStudyNamesTheBindingLimitAndTheClosestValue) {
  const Study s = study_from(R"({
    "parameters": {"gearbox_reduction": [15, 19], "current_limit_a": [60, 80]},
    "constraints": {"limits": [{"metric": "top_speed_mph", "min": 1000}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "search": {"method": "nlopt"}
  })");
  const SearchResult r = search(s);
  EXPECT_EQ(r.sweep.counts.feasible, 0u);
  EXPECT_EQ(r.sweep.counts.rejected(Verdict::limits), 4u);
  ASSERT_TRUE(r.optimizer.binding);
  EXPECT_EQ(r.optimizer.binding->verdict, Verdict::limits);
  EXPECT_EQ(r.optimizer.binding->description, "top_speed_mph >= 1000");
  const double pi = std::numbers::pi;
  const double k = 2.5 / 2 * 0.0254 / (15.0 * 20.0 / 30.0);
  const double top_mph = k * 1400.0 * 22.2 * 0.85 * 2 * pi / 60.0 / 0.44704;
  EXPECT_LT(relative_error(r.optimizer.binding->reached, top_mph), 1e-6);
}

// --- checks ---------------------------------------------------------------------------------

std::string check_message(const Study& s) {
  try {
    check_ready_to_run(s, SearchMethod::nlopt, 1e12);
  } catch (const InputError& e) {
    return e.problems().front();
  }
  return "";
}

// ride_height at tolerance 0 is eliminated (d_b = d_f + 1 in), so a bound-only algorithm needs
// no constraint: it is accepted, and finds the optimum.
TEST(NloptSearch, ABoundOnlyAlgorithmIsAcceptedWhenTheConstraintIsEliminated) {
  const std::string text = R"({
    "parameters": {
      "front_wheel_diameter_in": {"from": 1.5, "to": 3.5},
      "rear_wheel_diameter_in": {"from": 1.5, "to": 4.5}
    },
    "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5}},
    "objective": {"maximize": "top_speed_mph", "distance_ft": 16},
    "search": {"method": "nlopt", "algorithm": "LN_BOBYQA"}
  })";
  const Study s = study_from(text);
  EXPECT_EQ(check_message(s), "");
  const SearchResult r = search(s);
  ASSERT_FALSE(r.sweep.candidates.empty());
  // Top speed grows with the front wheel (eq. 72): the optimum is the largest, 3.5 in, with
  // the rear wheel 1 in larger.
  EXPECT_NEAR(r.sweep.candidates.front().design.front_wheel_diameter_in, 3.5, 1e-9);
  EXPECT_NEAR(r.sweep.candidates.front().design.rear_wheel_diameter_in, 4.5, 1e-9);
  EXPECT_TRUE(r.optimizer.constraints.empty());
  ASSERT_EQ(r.optimizer.eliminations.size(), 1u);

  Study limited = study_from(std::string(text).replace(
      text.find(R"("ride_height")"), 0, R"("limits": [{"metric": "traction_ratio", "min": 1}], )"));
  EXPECT_NE(check_message(limited).find("cannot take constraints"), std::string::npos);
}

TEST(NloptSearch, DefaultOptionsAreValid) { EXPECT_TRUE(SearchOptions{}.validate().empty()); }

TEST(NloptSearch, OptionsReportEveryProblemAtOnce) {
  SearchOptions o;
  o.algorithm = "LN_COBYAL";
  o.max_evaluations = 0;
  o.relative_tolerance = std::nan("");
  o.starts = 0;
  const auto problems = o.validate();
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].field, "algorithm");
  EXPECT_NE(problems[0].rule.find("did you mean \"LN_COBYLA\""), std::string::npos);
  EXPECT_EQ(problems[1].field, "max_evaluations");
  EXPECT_EQ(problems[2].field, "relative_tolerance");
  EXPECT_EQ(problems[3].field, "starts");
}

}  // namespace
}  // namespace drivesweep
