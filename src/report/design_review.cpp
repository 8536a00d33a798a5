#include "drivesweep/report/design_review.hpp"

#include "drivesweep/report/review_observer.hpp"

namespace drivesweep {

DesignReview make_design_review(const Study& study, const SweepResult& result) {
  DesignReview r;
  const ReviewObserver* observer = review_observer(result);
  // Only a run whose sweep streamed its feasible designs has a front (an NLopt search does not).
  if (observer && observer->pareto()) r.pareto = pareto_front(*observer->pareto());
  if (r.pareto && study.uncertainty) {
    // The front's designs at the nominal values, and the ranked designs' statistics across the
    // scenarios (each ranked design is feasible across them).
    r.pareto->nominal = observer->nominal_metrics();
    for (const Candidate& c : result.candidates) r.ranked_values.push_back(*c.scenario_statistics);
  } else if (r.pareto) {
    for (const Candidate& c : result.candidates) r.ranked_values.push_back(c.metrics);
  }
  r.sensitivity = result.sensitivity;
  if (observer && observer->maps()) r.heat_map = observer->maps()->heat_map();
  if (observer && observer->sample()) r.sample = observer->sample()->sorted();
  return r;
}

}  // namespace drivesweep
