#pragma once
// The result files of an NLopt search: the grid run's results.csv, results.json and report.md
// for its buildable candidates, plus the optimizer's own block and section.

#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/search/search.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The "optimizer" block: settings, strategy, relaxation (variables, eliminations, constraints,
// runs), evaluations, termination, the continuous optimum, the best buildable design and, when
// nothing is feasible, the constraint that binds.
[[nodiscard]] nlohmann::ordered_json optimizer_json(const Study& study, const SearchResult& r);
// results_json with the optimizer block after "counts". Deterministic: no timings. `review` is
// the search's, make_design_review(study, r.sweep).
[[nodiscard]] std::string search_results_json(const Study& study, const SearchResult& r,
                                              const DesignReview& review);
// report_markdown followed by an "Optimizer" section.
[[nodiscard]] std::string search_report_markdown(const Study& study, const SearchResult& r,
                                                 const DesignReview& review);
// Console lines: the search, the evaluations, the continuous optimum and the best buildable.
[[nodiscard]] std::string search_console_summary(const Study& study, const SearchResult& r);
// "NLopt LN_COBYLA, at most 2000 evaluations in all its runs, relative tolerance 1e-10, seed 1,
// 4 starts"
[[nodiscard]] std::string describe_search_settings(const SearchOptions& o);
// "top_speed_mph >= 1000 binds: the closest point reaches 46.5" for exit 1.
[[nodiscard]] std::string describe_binding(const Binding& b);

}  // namespace drivesweep
