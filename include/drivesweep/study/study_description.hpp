#pragma once
// Plain-language descriptions of a study's question, for `validate`, the console and report.md.

#include <string>
#include <vector>

#include "drivesweep/study/study.hpp"

namespace drivesweep {

// "minimize time_to_distance_s over 16 ft (4.8768 m)"; "none" without an objective.
[[nodiscard]] std::string describe_objective(const Study& study);
// One line per constraint, in the order they are applied; empty when there are none.
[[nodiscard]] std::vector<std::string> describe_constraints(const Study& study);
// A limit as its name in counts and messages: "traction_ratio >= 1", "1 <= traction_ratio <= 2".
[[nodiscard]] std::string limit_name(const MetricLimit& limit);
// "exact" or "euler (dt 0.02 s)", with the simulated time.
[[nodiscard]] std::string describe_simulation(const Study& study);

}  // namespace drivesweep
