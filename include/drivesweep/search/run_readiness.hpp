#pragma once
// What a well-formed study needs before a run starts, checked once at the library's entry, as
// Ceres' Solve starts with Solver::Options::IsValid: run_search makes this check first, run_sweep
// its grid part (check_grid_ready), and `drivesweep validate` and `run` make it before anything
// else.

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/grid_readiness.hpp"

namespace drivesweep {

class StudyEvaluation;

// Throws InputError, one line per problem, unless `study` can be run by `method`.
// Both: an objective.
// grid: check_grid_ready (sweep/grid_readiness.hpp).
// nlopt: no "report" block (Pareto, sensitivity, plots need a grid run); something to optimise
//   (a continuous or relaxable axis, not every one fixed by a constraint; else it suggests
//   "grid"); discrete axes a 64-bit grid index holds; at most max_designs buildable
//   combinations to enumerate; an algorithm that can take the constraints the search gives
//   NLopt (listing those that can) and has enough variables.
void check_ready_to_run(const Study& study, SearchMethod method, double max_designs);
// The same on the run's evaluation (of the study it checks), whose judges it uses for the
// search's problems rather than building its own.
void check_ready_to_run(const StudyEvaluation& evaluation, SearchMethod method, double max_designs);

}  // namespace drivesweep
