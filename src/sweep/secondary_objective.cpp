#include "drivesweep/sweep/secondary_objective.hpp"

namespace drivesweep {

SecondaryObjective secondary_objective(const Study& study) noexcept {
  if (!study.objective || !study.objective->then) return kSecondaryObjective;
  return {study.objective->then->metric, study.objective->then->maximize, 0.0};
}

}  // namespace drivesweep
