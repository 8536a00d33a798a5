#pragma once
// A ranked design as a run carries it to the outputs: its place, design and metrics, and an
// uncertain study's values across the scenarios.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/rank_key.hpp"

namespace drivesweep {

// A design's objective values across the scenarios.
struct RobustSpread {
  double statistic = 0;  // the study's statistic
  double min = 0, mean = 0, p10 = 0, p90 = 0, max = 0;
  // The share of scenarios in which every limit holds and the objective is reached.
  double share_meeting = 0;
};

struct Candidate {
  std::size_t rank = 0;  // 1-based
  std::uint64_t grid_index = 0;
  Design design;
  Metrics metrics;  // at the nominal values
  // An uncertain study's: its objective across the scenarios (what it is ranked by), and its
  // rank at the nominal values among the designs feasible there, counted over all of them (none
  // when it is infeasible there, or the count was interrupted).
  std::optional<RobustSpread> robust;
  std::optional<std::size_t> nominal_rank;
  // Where it ranks (the objective's key, then the secondary objective's): what tells whether it
  // ties another ranked design. Unset (zero) for a design NLopt's relaxation found alone.
  RankKey key;
  // An uncertain study with Pareto metrics: its statistics across the scenarios on the Pareto
  // axes and the objective, NaN on every other metric (what its Pareto front compares).
  std::optional<Metrics> scenario_statistics;
};

// What a candidate is ranked by: its objective's value, or an uncertain study's statistic.
[[nodiscard]] double ranked_value(const Study& study, const Candidate& c) noexcept;

}  // namespace drivesweep
