#include "drivesweep/report/design_review.hpp"

#include "drivesweep/report/review_observer.hpp"

namespace drivesweep {

DesignReview make_design_review(const Study& study, const SweepResult& result) {
  DesignReview r;
  const ReviewObserver* observer = review_observer(result);
  // Only a run whose sweep streamed its feasible designs has a front (an NLopt search does not).
  if (observer && observer->pareto()) r.pareto = pareto_front(*observer->pareto());
  if (!study.report.sensitivity.empty() && study.objective) {
    r.sensitivity = compute_sensitivity(study, result.candidates);
  }
  if (observer && observer->maps()) r.heat_map = observer->maps()->heat_map();
  if (observer && observer->sample()) r.sample = observer->sample()->sorted();
  return r;
}

}  // namespace drivesweep
