#include "support/brute_force.hpp"

#include <cmath>

#include "drivesweep/model/metrics.hpp"

namespace drivesweep::test {

void count_traction_limited_design(const Study& study, const Design& d, Counts& c) {
  const Metrics m = compute_metrics(d, study.simulation, study.distance_m);
  if (!(m[Metric::traction_ratio] >= 1.0)) {
    c.reject({Verdict::limits, 0});
  } else if (!std::isfinite(m[Metric::time_to_distance_s])) {
    c.reject({Verdict::unreachable, 0});
  } else {
    ++c.feasible;
  }
}

SweepResult sweep(const Study& study, bool prune, unsigned jobs) {
  SweepOptions o;
  o.jobs = jobs;
  o.top = study.top;
  o.prune = prune;
  return run_sweep(study, o);
}

}  // namespace drivesweep::test
