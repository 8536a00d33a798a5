#pragma once
// Where a study's baseline (its current design) stands: its verdict and metrics, and how many of
// the feasible designs rank before it in the sweep's order (the objective, then the secondary
// objective, then grid order). A baseline that is not a design of the grid takes the place after
// the grid designs it ties with on both objectives.

#include <cstdint>
#include <optional>

#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

struct BaselineStanding {
  Evaluation evaluation;  // its verdict and metrics (computed even when it fails a constraint)
  std::optional<std::uint64_t> grid_index;  // set: the baseline is this design of the grid
  // The feasible designs that rank before it, where they are counted exactly (a feasible
  // baseline of a grid run); then its rank is ahead + 1.
  std::optional<std::uint64_t> ahead;

  [[nodiscard]] bool feasible() const noexcept { return evaluation.verdict == Verdict::feasible; }
};

}  // namespace drivesweep
