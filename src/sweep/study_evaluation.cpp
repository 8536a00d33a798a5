#include "drivesweep/sweep/study_evaluation.hpp"

#include <limits>

#include "drivesweep/sweep/nominal_judge.hpp"
#include "drivesweep/sweep/scenario_judge.hpp"

namespace drivesweep {

StudyEvaluation::StudyEvaluation(const Study& study)
    : study_(study), evaluator_(study), judges_baseline_(study.baseline.has_value()) {
  if (study.uncertainty) scenarios_.emplace(*study.uncertainty);
}

std::unique_ptr<DesignJudge> StudyEvaluation::make_judge() const {
  if (scenarios_) return std::make_unique<ScenarioJudge>(study_, evaluator_, *scenarios_);
  return std::make_unique<NominalJudge>(study_, evaluator_);
}

BaselineJudgement StudyEvaluation::baseline(std::optional<std::uint64_t> grid_index) const {
  const Design& d = study_.baseline->design;
  BaselineJudgement b;
  b.standing.grid_index = grid_index;
  Evaluation& e = b.standing.evaluation;
  BeltFits belts;
  if (evaluator_.geometric_verdict(d, belts) != Verdict::feasible) {
    e = evaluator_.evaluate_with_metrics(d);  // its geometric verdict, and its metrics all the same
    return b;
  }
  const std::unique_ptr<DesignJudge> judge = make_judge();  // j's metrics live as long as it
  const Judgement j = judge->judge(d, belts);
  // Its nominal metrics: the judge's, when it judged at the nominal values.
  e.metrics = j.nominal_metrics != nullptr ? *j.nominal_metrics : evaluator_.evaluate(d).metrics;
  e.verdict = j.rejection.verdict;
  e.limit = j.rejection.limit;
  e.objective = e.metrics[evaluator_.objective_metric()];
  if (!b.standing.feasible()) return b;
  e.objective = j.objective;
  b.place = RankedIndex{j.key, grid_index.value_or(std::numeric_limits<std::uint64_t>::max())};
  return b;
}

}  // namespace drivesweep
