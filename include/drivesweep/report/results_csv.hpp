#pragma once
// The three result files of a run (product.md): results.csv, results.json and report.md.

#include <string>

#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// Ranked: rank, every parameter, every metric; unknown values empty.
[[nodiscard]] std::string results_csv(const Study& study, const SweepResult& result);
// Study name, tool version, study hash, counts, candidates. No timings: the same study gives
// the same bytes on any machine and for any number of threads.
[[nodiscard]] std::string results_json(const Study& study, const SweepResult& result);
// A design-review page: the question, the fixed parameters, the constraints, the assumptions
// never measured, the counts, the top-N table, then the Pareto, sensitivity and plots sections
// (review_markdown.hpp; `plots` says what became of the plots).
[[nodiscard]] std::string report_markdown(const Study& study, const SweepResult& result,
                                          const PlotOutcome& plots = {});

}  // namespace drivesweep
