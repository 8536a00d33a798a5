#pragma once
// The ranked table of a run: rank, the parts and parameters that vary, the key metrics, units in
// headers.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/report/text_table.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

[[nodiscard]] TextTable ranked_table(const Study& study, const SweepResult& result,
                                     std::size_t top);

// The ranked table's columns, `first` heading the first one, and no rows.
[[nodiscard]] TextTable ranked_columns(const Study& study, std::string first);
// One row of those columns: `first`, the parts the design takes (from its grid index when it
// has one, else from its values), then its varying parameters and key metrics.
[[nodiscard]] std::vector<std::string> ranked_row(
    const Study& study, std::string first, const Design& d, const Metrics& m,
    std::optional<std::uint64_t> grid_index = std::nullopt);

}  // namespace drivesweep
