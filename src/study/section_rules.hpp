#pragma once
// The rules that relate one section of a study to another, checked once both are read: the
// search method against the part axes and the weight budget, each named metric against what the
// study gives it, and the keys that apply across scenarios against the "uncertainty" block. Each
// reports its problems to the study's Diagnostics, at the place the rule concerns.

#include "drivesweep/study/study.hpp"
#include "study/metric_needs.hpp"
#include "study/study_givens.hpp"

namespace drivesweep {

// The NLopt search has no part axes or weight budget.
void check_search_takes_parts(const Study& study, const StudyGivens& givens);

// Every metric of a limit, the objective and its tie-break must have what it needs (`inputs`):
// a distance, p and q, the physical model, a heat capacity or a belt.
void check_metric_needs(const Study& study, const MetricInputs& inputs, const StudyGivens& givens);

// A statistic or a limit's probability needs scenarios to apply to. In an uncertain study (call
// it after its objective's statistic has its default) a Pareto axis takes the objective's
// statistic, and a yes/no metric has no mean.
void check_scenario_keys(const Study& study, const StudyGivens& givens);

}  // namespace drivesweep
