#pragma once
// The "pareto" and "sensitivity" blocks of results.json (issue 6), each present when the study
// asks for it. Unknown or unreached values are null: no NaN or infinity is written.

#include <nlohmann/json.hpp>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// Adds the blocks to `j` (a results.json object). Deterministic for any number of threads.
void add_review_json(const Study& study, const SweepResult& result, nlohmann::ordered_json& j);

}  // namespace drivesweep
