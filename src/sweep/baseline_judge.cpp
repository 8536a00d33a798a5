#include "drivesweep/sweep/baseline_judge.hpp"

#include <limits>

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

std::optional<RobustOutcome> judge_baseline_across_scenarios(BaselineStanding& standing,
                                                             const Study& study,
                                                             const Evaluator& evaluator,
                                                             const ScenarioSet& scenarios) {
  Evaluation& e = standing.evaluation;
  if (evaluator.geometric_verdict(study.baseline->design) != Verdict::feasible) {
    return std::nullopt;
  }
  RobustJudge judge(study, evaluator, scenarios);
  const RobustOutcome outcome = judge.judge(study.baseline->design);
  e.verdict = outcome.rejection.verdict;
  e.limit = outcome.rejection.limit;
  if (standing.feasible()) e.objective = outcome.statistic;
  return outcome;
}

}  // namespace drivesweep
