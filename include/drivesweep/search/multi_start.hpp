#pragma once
// The multi-start driver: NLopt run on a ContinuousProblem once per start point, every run
// feeding the problem's one point tracker.

#include <vector>

#include "drivesweep/search/continuous_problem.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/search/search_outcome.hpp"

namespace drivesweep {

// The NLopt problem of `problem`: its variables' bounds, a tenth of each interval as the first
// step, and callbacks that ask the problem for a point's objective and constraint values.
[[nodiscard]] NloptProblem nlopt_problem_of(ContinuousProblem& problem);

// Runs NLopt once per start (seed + i for start i); stops early when settings.stop is set or
// settings.budget is spent (its last run ends budget_reached). Makes no run when the problem is
// infeasible before any evaluation, and with no variables judges the one design instead.
std::vector<RunRecord> solve_from_starts(ContinuousProblem& problem, const NloptSettings& settings,
                                         const std::vector<StartPoint>& starts);

}  // namespace drivesweep
