#include "drivesweep/report/design_review.hpp"

#include <algorithm>
#include <array>
#include <span>

#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/sweep/axis_statistics.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"

namespace drivesweep {
namespace {

// The front's designs at the nominal values, kBatchLanes at a time (each met the constraints).
std::vector<Metrics> nominal_metrics(const Evaluator& evaluator,
                                     const std::vector<ParetoGroup>& groups) {
  std::vector<Metrics> out(groups.size());
  std::array<Design, kBatchLanes> designs;
  std::array<Evaluation, kBatchLanes> evaluations;
  for (std::size_t begin = 0; begin < groups.size(); begin += kBatchLanes) {
    const std::size_t n = std::min(kBatchLanes, groups.size() - begin);
    for (std::size_t l = 0; l < n; ++l) designs[l] = groups[begin + l].design;
    evaluator.judge_batch(std::span(designs).first(n), std::span(evaluations).first(n));
    for (std::size_t l = 0; l < n; ++l) out[begin + l] = evaluations[l].metrics;
  }
  return out;
}

// An uncertain study's front: the nominal values of its designs, and the ranked designs'
// statistics on the Pareto axes (each ranked design is feasible across the scenarios).
void add_values_across_scenarios(const Study& study, const SweepResult& result, DesignReview& r) {
  const Evaluator evaluator(study);
  r.pareto->nominal = nominal_metrics(evaluator, r.pareto->groups);
  const ScenarioSet scenarios(*study.uncertainty);
  RobustJudge judge(study, evaluator, scenarios);
  AxisStatistics axes(study);
  judge.stream_to(axes);
  for (const Candidate& c : result.candidates) {
    r.ranked_values.push_back(axes.values(judge.judge(c.design).statistic));
  }
}

}  // namespace

DesignReview make_design_review(const Study& study, const SweepResult& result) {
  DesignReview r;
  const ReviewObserver* observer = review_observer(result);
  // Only a run whose sweep streamed its feasible designs has a front (an NLopt search does not).
  if (observer && observer->pareto()) r.pareto = pareto_front(*observer->pareto());
  if (r.pareto && study.uncertainty) {
    add_values_across_scenarios(study, result, r);
  } else if (r.pareto) {
    for (const Candidate& c : result.candidates) r.ranked_values.push_back(c.metrics);
  }
  if (!study.report.sensitivity.empty() && study.objective) {
    r.sensitivity = compute_sensitivity(study, result.candidates);
  }
  if (observer && observer->maps()) r.heat_map = observer->maps()->heat_map();
  if (observer && observer->sample()) r.sample = observer->sample()->sorted();
  return r;
}

}  // namespace drivesweep
