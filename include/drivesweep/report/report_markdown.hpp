#pragma once
// report.md (docs/design-review.md): a design-review page.

#include <string>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// The question, the fixed parameters, the constraints, the assumptions never measured, the
// counts, the top-N table, then the review's Pareto, sensitivity and plots sections
// (review_markdown.hpp; `plots` says what became of the plots).
[[nodiscard]] std::string report_markdown(const Study& study, const SweepResult& result,
                                          const DesignReview& review,
                                          const PlotOutcome& plots = {});

}  // namespace drivesweep
