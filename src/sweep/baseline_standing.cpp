#include "drivesweep/sweep/baseline_standing.hpp"

namespace drivesweep {

BaselineStanding judge_baseline(const Baseline& baseline, const Evaluator& evaluator,
                                std::optional<std::uint64_t> grid_index) {
  BaselineStanding s;
  s.evaluation = evaluator.evaluate_with_metrics(baseline.design);
  s.grid_index = grid_index;
  return s;
}

RankedIndex ranked_entry(const BaselineStanding& standing, const Evaluator& evaluator) noexcept {
  return {evaluator.rank_key(standing.evaluation.metrics),
          standing.grid_index.value_or(std::numeric_limits<std::uint64_t>::max())};
}

}  // namespace drivesweep
