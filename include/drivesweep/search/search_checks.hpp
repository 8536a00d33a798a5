#pragma once
// Checks an NLopt search needs beyond a well-formed study, made before any work starts (the
// settings themselves are checked when the study is loaded).

#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Throws InputError, one line per problem: no objective; a "report" block (Pareto,
// sensitivity, plots need a grid run); nothing to optimise (no continuous or
// relaxable axis, or every one fixed by a constraint; suggests "grid"); an algorithm that cannot
// take the constraints the search gives NLopt (listing those that can), or has too few variables;
// more buildable combinations to enumerate than max_combinations.
void check_search_study(const Study& study, double max_combinations);

}  // namespace drivesweep
