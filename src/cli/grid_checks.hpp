#pragma once
// Checks a grid search needs beyond a well-formed study, made before any work starts.

#include "drivesweep/study/study.hpp"

namespace drivesweep::cli {

// The default of --max-designs: a raw grid above this is almost surely a mistyped step.
inline constexpr double kDefaultMaxDesigns = 1e12;

// Throws InputError: no objective, a continuous interval (ask for a step or count), a raw grid
// larger than max_designs.
void check_grid_study(const Study& study, double max_designs);

}  // namespace drivesweep::cli
