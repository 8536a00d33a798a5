#pragma once
// The last steps of the tests' nested-loop brute forces, written once: a design that met the
// geometric constraints is judged on its metrics (traction_ratio >= 1, then whether it reaches
// the objective), and a study is swept with or without pruning.

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep::test {

// Counts d in c: under limits when its traction ratio is below 1, under unreachable when it does
// not reach the study's distance, feasible otherwise (the studies' one limit).
void count_traction_limited_design(const Study& study, const Design& d, Counts& c);

// run_sweep with study.top, `jobs` threads, pruned or not.
[[nodiscard]] SweepResult sweep(const Study& study, bool prune, unsigned jobs = 1);

}  // namespace drivesweep::test
