// Tests of check_ready_to_run, the check a study passes before any run starts, and that
// run_sweep and run_search make it first: a study not ready for the run throws InputError with
// every problem (the texts of the documented errors) and no work is done.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/search/search.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {
namespace {

Study study_from(const std::string& text) { return load_study(parse_json_text(text, "r.json")); }

// The problems `run` throws as InputError; empty when it throws nothing.
std::vector<std::string> problems_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

std::vector<std::string> readiness(const Study& s, SearchMethod method, double max_designs) {
  return problems_of([&] { check_ready_to_run(s, method, max_designs); });
}

const std::string kObjective = R"("objective": {"maximize": "top_speed_mph"})";
const std::string kNoObjective =
    "r.json: /objective: missing; a run ranks designs by an objective, e.g. "
    R"({"minimize": "time_to_distance_s", "distance_ft": 16})";
const std::string kSearchNoObjective =
    "r.json: /objective: missing; a search optimises an objective, e.g. "
    R"({"minimize": "time_to_distance_s", "distance_ft": 16})";
const std::string kContinuous =
    R"(r.json: /parameters/front_wheel_diameter_in = 2 to 3 (continuous); a grid search needs )"
    R"(discrete values: add "step" or "count")";

// Four designs: 2 gearboxes x 2 current limits.
const std::string kFour =
    R"("parameters": {"gearbox_reduction": [15, 19], "current_limit_a": [60, 80]})";

TEST(RunReadiness, AGridRunNeedsAnObjectiveAndDiscreteAxesReportedTogether) {
  const Study s =
      study_from(R"({"parameters": {"front_wheel_diameter_in": {"from": 2, "to": 3}}})");
  EXPECT_EQ(readiness(s, SearchMethod::grid, 1e12),
            (std::vector<std::string>{kNoObjective, kContinuous}));
}

TEST(RunReadiness, ASearchTakesTheContinuousAxesAGridCannot) {
  const Study s = study_from(R"({"parameters": {"front_wheel_diameter_in": {"from": 2, "to": 3}},
                                 "objective": {"maximize": "top_speed_mph"}})");
  EXPECT_TRUE(readiness(s, SearchMethod::nlopt, 1e12).empty());
  EXPECT_EQ(readiness(s, SearchMethod::grid, 1e12), (std::vector<std::string>{kContinuous}));
}

TEST(RunReadiness, ASearchNeedsAnObjectiveAndNoReportBlock) {
  const Study s = study_from("{" + kFour + R"(, "report": {"plots": true}})");
  EXPECT_EQ(readiness(s, SearchMethod::nlopt, 1e12),
            (std::vector<std::string>{
                kSearchNoObjective,
                "r.json: /report: the Pareto front, sensitivity table and plots are built from a "
                "grid run's feasible designs, which an NLopt search does not visit; drop "
                R"("report" or use "search": {"method": "grid"})"}));
}

TEST(RunReadiness, ASearchNeedsSomethingToOptimise) {
  const Study s = study_from(R"({"parameters": {"gearbox_reduction": 19}, )" + kObjective + "}");
  EXPECT_EQ(readiness(s, SearchMethod::nlopt, 1e12),
            (std::vector<std::string>{
                "r.json: /parameters: nothing to optimise: no parameter is a continuous interval "
                R"({"from", "to"} or has more than one value; use "search": {"method": "grid"} )"
                "(or simulate one design)"}));
}

// --max-designs bounds a grid's raw designs and a search's buildable combinations (here both 4).
TEST(RunReadiness, MoreDesignsThanMaxDesignsAreRefused) {
  const Study s = study_from("{" + kFour + ", " + kObjective + "}");
  EXPECT_TRUE(readiness(s, SearchMethod::grid, 4).empty());
  EXPECT_TRUE(readiness(s, SearchMethod::nlopt, 4).empty());
  const std::vector<std::string> grid = readiness(s, SearchMethod::grid, 3);
  const std::vector<std::string> search = readiness(s, SearchMethod::nlopt, 3);
  EXPECT_EQ(grid, (std::vector<std::string>{
                      "r.json: /parameters: the raw grid has 4 designs, more than --max-designs "
                      "(3); narrow a range, coarsen a step, or raise --max-designs"}));
  EXPECT_EQ(search, (std::vector<std::string>{
                        "r.json: /parameters: the buildable search enumerates 4 combinations, "
                        "more than --max-designs (3); make an axis continuous, coarsen a step, or "
                        "raise --max-designs"}));
}

// The raw designs a run counted, run_sweep's and run_search's alike.
std::uint64_t sweep_total(const Study& s, double max_designs) {
  SweepOptions o;
  o.max_designs = max_designs;
  return run_sweep(s, o).counts.total;
}
std::uint64_t search_total(const Study& s, double max_designs) {
  SearchRunOptions o;
  o.max_designs = max_designs;
  return run_search(s, o).sweep.counts.total;
}

TEST(RunReadiness, RunSweepAndRunSearchCheckFirst) {
  struct Run {
    const char* name;
    std::uint64_t (*total)(const Study&, double);
    std::string no_objective;
  };
  const Study none = study_from("{" + kFour + "}");
  const Study four = study_from("{" + kFour + ", " + kObjective + "}");
  for (const Run& run : {Run{"run_sweep", sweep_total, kNoObjective},
                         Run{"run_search", search_total, kSearchNoObjective}}) {
    SCOPED_TRACE(run.name);
    EXPECT_EQ(problems_of([&] { (void)run.total(none, 1e12); }),
              (std::vector<std::string>{run.no_objective}));
    EXPECT_EQ(problems_of([&] { (void)run.total(four, 3); }).size(), 1u);  // 4 designs
    EXPECT_EQ(run.total(four, 4), 4u);
  }
}

TEST(RunReadiness, RunSweepTakesTheGridOfASearchStudyAndRefusesItsContinuousAxes) {
  const Study discrete =
      study_from("{" + kFour + ", " + kObjective + R"(, "search": {"method": "nlopt"}})");
  EXPECT_EQ(run_sweep(discrete, SweepOptions{}).counts.total, 4u);
  const Study continuous =
      study_from(R"({"parameters": {"front_wheel_diameter_in": {"from": 2, "to": 3}}, )" +
                 kObjective + R"(, "search": {"method": "nlopt"}})");
  EXPECT_EQ(problems_of([&] { (void)run_sweep(continuous, SweepOptions{}); }),
            (std::vector<std::string>{kContinuous}));
}

}  // namespace
}  // namespace drivesweep
