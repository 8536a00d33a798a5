#pragma once
// What a well-formed study needs before a grid run starts, checked at the library's entry (as
// Ceres' Solve starts with Solver::Options::IsValid): run_sweep makes this check first.
// check_ready_to_run (search/run_readiness.hpp) makes it for a grid study.

#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The default of --max-designs: a raw grid above this is almost surely a mistyped step.
inline constexpr double kDefaultMaxDesigns = 1e12;

// Throws InputError, one line per problem, unless `study` can be swept as a grid: an
// objective; every axis discrete (a continuous interval asks for a step or count); a raw grid of
// at most max_designs.
void check_grid_ready(const Study& study, double max_designs);

}  // namespace drivesweep
