#pragma once
// What a well-formed study needs before a run starts, checked once at the library's entry, as
// Ceres' Solve starts with Solver::Options::IsValid: run_sweep and run_search make this check
// first, and `drivesweep validate` and `run` make it before anything else.

#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The default of --max-designs: a raw grid above this is almost surely a mistyped step.
inline constexpr double kDefaultMaxDesigns = 1e12;

// Throws InputError, one line per problem, unless `study` can be run by `method`.
// Both: an objective.
// grid: every axis discrete (a continuous interval asks for a step or count); a raw grid of at
//   most max_designs.
// nlopt: no "report" block (Pareto, sensitivity, plots need a grid run); something to optimise
//   (a continuous or relaxable axis, not every one fixed by a constraint; else it suggests
//   "grid"); discrete axes a 64-bit grid index holds; at most max_designs buildable
//   combinations to enumerate; an algorithm that can take the constraints the search gives
//   NLopt (listing those that can) and has enough variables.
void check_ready_to_run(const Study& study, SearchMethod method, double max_designs);

}  // namespace drivesweep
