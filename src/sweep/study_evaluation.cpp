#include "drivesweep/sweep/study_evaluation.hpp"

#include <limits>

namespace drivesweep {

StudyEvaluation::StudyEvaluation(const Study& study) : study_(study), evaluator_(study) {
  if (study.uncertainty) scenarios_.emplace(*study.uncertainty);
}

std::unique_ptr<RobustJudge> StudyEvaluation::judge_across_scenarios() const {
  if (!scenarios_) return nullptr;
  return std::make_unique<RobustJudge>(study_, evaluator_, *scenarios_);
}

BaselineJudgement StudyEvaluation::baseline(std::optional<std::uint64_t> grid_index) const {
  const Design& d = study_.baseline->design;
  BaselineJudgement b;
  Evaluation& e = b.standing.evaluation;
  e = evaluator_.evaluate_with_metrics(d);
  b.standing.grid_index = grid_index;
  const std::uint64_t index = grid_index.value_or(std::numeric_limits<std::uint64_t>::max());
  if (!scenarios_) {
    if (b.standing.feasible()) b.place = RankedIndex{evaluator_.rank_key(e.metrics), index};
    return b;
  }
  if (evaluator_.geometric_verdict(d) != Verdict::feasible) return b;
  RobustJudge judge(study_, evaluator_, *scenarios_);
  const RobustOutcome outcome = judge.judge(d);
  e.verdict = outcome.rejection.verdict;
  e.limit = outcome.rejection.limit;
  if (!b.standing.feasible()) return b;
  e.objective = outcome.statistic;
  b.place = RankedIndex{judge.rank_key(d, outcome), index};
  return b;
}

}  // namespace drivesweep
