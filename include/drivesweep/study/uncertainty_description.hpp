#pragma once
// How `validate` shows a study's uncertainty block.

#include <string>
#include <vector>

#include "drivesweep/study/study.hpp"

namespace drivesweep {

// "96 scenarios, the same for every design (3 value combinations x 32 sobol draws, seed 9)",
// then one line per uncertain parameter with its values or distribution and its nominal value.
// Precondition: study.uncertainty is set.
[[nodiscard]] std::vector<std::string> describe_uncertainty(const Study& study);

}  // namespace drivesweep
