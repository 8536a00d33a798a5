#include "drivesweep/sweep/candidate.hpp"

namespace drivesweep {

double ranked_value(const Study& study, const Candidate& c) noexcept {
  return c.robust ? c.robust->statistic : c.metrics[study.objective->metric];
}

}  // namespace drivesweep
