#pragma once
// The fit as `drivesweep fit` reports it: the free parameters fitted to the logs and judged
// (bound_hits.hpp, identifiability.hpp, each log's time-span hint). While the logs cannot
// identify a free parameter, it is held at the design's value and the others are fitted again
// with it held, so that what fitted-design.json writes is one fit of the logs: the residuals, the
// standard errors and the plots are the written design's. A held parameter's entry of x keeps
// the all-free fit's value (FitOutcome::written_x gives the design's), with no standard error;
// its bound hit, if any, is the all-free fit's.

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_report.hpp"
#include "drivesweep/fit/least_squares.hpp"

namespace drivesweep {

// Fills outcome's fit, stats, at_bounds, not_identifiable, held_refit and warnings from the
// settings in outcome.settings; sets the problem's weights to the written design's fit. An
// interrupted fit (outcome.fit.interrupted) is left unjudged.
void fit_and_judge(FitProblem& problem, FitOutcome& outcome, const FitControl& control = {});

}  // namespace drivesweep
