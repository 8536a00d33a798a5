#include <limits>

#include "drivesweep/model/match.hpp"

namespace drivesweep {

// The interface only, for now: every metric NaN.
PushTurnMetrics compute_push_turn_metrics(const Design&, const SimulationSettings&) noexcept {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  return {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
}

}  // namespace drivesweep
