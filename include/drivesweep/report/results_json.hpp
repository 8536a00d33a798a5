#pragma once
// results.json (docs/design-review.md): the study, the tool, the counts, the ranked candidates and
// the design review's "pareto" and "sensitivity" blocks. No timings: the same study gives the same
// bytes on any machine and for any number of threads.

#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// The document as an object, for writers that add blocks of their own (an NLopt search's).
[[nodiscard]] nlohmann::ordered_json results_json_object(const Study& study,
                                                         const SweepResult& result,
                                                         const DesignReview& review);
// The document as written, indented by 2 and ending in a newline.
[[nodiscard]] std::string results_json(const Study& study, const SweepResult& result,
                                       const DesignReview& review);

}  // namespace drivesweep
