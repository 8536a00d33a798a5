#include "drivesweep/sweep/nominal_judge.hpp"

#include <cassert>

namespace drivesweep {

NominalJudge::NominalJudge(const Study& study, const Evaluator& evaluator) noexcept
    : study_(study), evaluator_(evaluator), has_then_(study.objective && study.objective->then) {}

Judgement NominalJudge::judgement_of(const Evaluation& e) const noexcept {
  Judgement j;
  j.rejection = e.rejection();
  j.objective = e.objective;
  if (has_then_) j.secondary = e.metrics[evaluator_.secondary().metric];
  if (e.verdict == Verdict::feasible) j.key = evaluator_.rank_key(e.metrics);
  j.shown = &e.metrics;
  j.nominal_metrics = &e.metrics;
  return j;
}

void NominalJudge::judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                               std::span<Judgement> out) {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  const std::span<Evaluation> lanes = std::span(evaluations_).first(designs.size());
  evaluator_.judge_batch(designs, belts, lanes);
  for (std::size_t l = 0; l < lanes.size(); ++l) out[l] = judgement_of(lanes[l]);
}

Judgement NominalJudge::judge_each_scenario(const Design& d, const ScenarioListener& hear) {
  Evaluation& e = evaluations_[0];
  e.metrics = compute_metrics(d, study_.simulation, study_.distance_m);
  evaluator_.set_belt_metrics(d, e.metrics);
  hear(d, e.metrics);
  evaluator_.set_judgement(e);
  return judgement_of(e);
}

}  // namespace drivesweep
