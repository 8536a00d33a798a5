#pragma once
// What an uncertain study's outputs add for its ranked designs: the objective across the
// scenarios (the statistic they are ranked by, its spread, the share of scenarios meeting every
// limit) beside the nominal value and rank, in report.md, the console and results.csv/json.

#include <string>
#include <vector>

#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// "worst time_to_distance_s across 25 scenarios": what an uncertain study ranks by.
[[nodiscard]] std::string ranked_by(const Study& study);
// The console's line above the ranked table of an uncertain study ("" for another).
[[nodiscard]] std::string robust_console_note(const Study& study);
// report.md's section "Across the scenarios" ("" for a study without an uncertainty block),
// linking the plot of the spread when `plots` drew it.
[[nodiscard]] std::string robust_markdown(const Study& study, const SweepResult& result,
                                          const PlotOutcome& plots);
// The nominal rank as shown in tables: the number, or "-" when the design is infeasible at the
// nominal values (or its rank was not counted: a continuous search, an interrupted run).
[[nodiscard]] std::string nominal_rank_cell(const Candidate& c);

// results.csv's extra columns for an uncertain study, and a candidate's values in them (empty
// where unknown).
[[nodiscard]] std::vector<std::string> robust_csv_headers(const Study& study);
[[nodiscard]] std::vector<std::string> robust_csv_values(const Candidate& c);

// An uncertain study's Pareto front: pareto.csv's extra columns (robust_METRIC per Pareto
// metric, after the nominal values), a group's values in them (its statistics, `values`), and
// what report.md says the front is over ("the worst of each across 25 scenarios, ...").
[[nodiscard]] std::vector<std::string> robust_pareto_csv_headers(const Study& study);
[[nodiscard]] std::vector<std::string> robust_pareto_csv_values(const Study& study,
                                                                const Metrics& values);
[[nodiscard]] std::string robust_pareto_note(const Study& study);

}  // namespace drivesweep
