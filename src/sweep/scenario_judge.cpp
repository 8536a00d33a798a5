#include "drivesweep/sweep/scenario_judge.hpp"

#include <cassert>

namespace drivesweep {

ScenarioJudge::ScenarioJudge(const Study& study, const Evaluator& evaluator,
                             const ScenarioSet& scenarios)
    : study_(study), robust_(study, evaluator, scenarios) {}

Judgement ScenarioJudge::judgement_of(const Design& d, const RobustOutcome& o) const noexcept {
  Judgement j;
  j.rejection = o.rejection;
  j.objective = o.statistic;
  j.secondary = o.secondary;
  if (o.rejection.verdict == Verdict::feasible) j.key = robust_.rank_key(d, o);
  return j;
}

void ScenarioJudge::judge_batch(std::span<const Design> designs, std::span<const BeltFits>,
                                std::span<Judgement> out) {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  if (!axes_) {
    const std::span<RobustOutcome> outcomes = std::span(outcomes_).first(designs.size());
    robust_.judge_batch(designs, outcomes);
    if (robust_.interrupted()) return;
    for (std::size_t l = 0; l < designs.size(); ++l) out[l] = judgement_of(designs[l], outcomes[l]);
    return;
  }
  for (std::size_t l = 0; l < designs.size(); ++l) {
    const RobustOutcome o = robust_.judge(designs[l]);
    if (robust_.interrupted()) return;
    out[l] = judgement_of(designs[l], o);
    if (o.rejection.verdict != Verdict::feasible) continue;
    shown_[l] = axes_->values(o.statistic);  // of the design just judged
    out[l].shown = &shown_[l];
  }
}

Judgement ScenarioJudge::judge_each_scenario(const Design& d, const ScenarioListener& hear) {
  robust_.observe_scenarios(hear);
  const RobustOutcome o = robust_.judge(d);
  robust_.observe_scenarios(nullptr);
  if (robust_.interrupted()) return {};
  Judgement j = judgement_of(d, o);
  j.objective = robust_.last_statistic();  // whatever the verdict
  return j;
}

void ScenarioJudge::add_spread(Candidate& c) {
  c.robust = robust_.spread(c.design);
  if (axes_) c.scenario_statistics = axes_->values(c.robust->statistic);
}

void ScenarioJudge::show_pareto_statistics() { robust_.stream_to(axes_.emplace(study_)); }

}  // namespace drivesweep
