#pragma once
// The ranked table of a run: rank, the parameters that vary, the key metrics, units in headers.

#include <cstddef>

#include "drivesweep/report/text_table.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

[[nodiscard]] TextTable ranked_table(const Study& study, const SweepResult& result,
                                     std::size_t top);

}  // namespace drivesweep
