#pragma once
// Judges a study's baseline (its current design): at the nominal values, then, in an uncertain
// study, across the scenarios; and the place a feasible one takes in the ranking.

#include <cstdint>
#include <optional>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/baseline_standing.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {

// The baseline's verdict and metrics, and its grid index when it is a design of the grid.
[[nodiscard]] BaselineStanding judge_baseline(const Baseline& baseline, const Evaluator& evaluator,
                                              std::optional<std::uint64_t> grid_index);

// The entry a feasible baseline ranks as: its rank key and its grid index, or one past every
// grid index when it is not a grid design (so that the grid designs it ties with rank first).
[[nodiscard]] RankedIndex ranked_entry(const BaselineStanding& standing,
                                       const Evaluator& evaluator) noexcept;

// An uncertain study's baseline, which judge_baseline judged at the nominal values: if it meets
// the geometric constraints, judged across the scenarios, its verdict that one and, when it
// passes, its objective the statistic (its metrics stay the nominal ones); the outcome then.
std::optional<RobustOutcome> judge_baseline_across_scenarios(BaselineStanding& standing,
                                                             const Study& study,
                                                             const Evaluator& evaluator,
                                                             const ScenarioSet& scenarios);

}  // namespace drivesweep
