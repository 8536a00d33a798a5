#pragma once
// The design review's "pareto" and "sensitivity" blocks of results.json, each present when the
// study asks for it. Unknown or unreached values are null: no NaN or infinity is written.

#include <nlohmann/json.hpp>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Adds the blocks to `j` (a results.json object).
void add_review_json(const Study& study, const DesignReview& review, nlohmann::ordered_json& j);

}  // namespace drivesweep
