#include <limits>

#include "drivesweep/model/match.hpp"

namespace drivesweep {

// The interface only, for now: every match is unreachable.
MatchOutcome run_match(const Design&, const SimulationSettings&, const Match&,
                       std::vector<MatchSample>*) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MatchOutcome o;
  o.reachable = false;
  o.peak_winding_c = o.end_winding_c = o.end_case_c = o.charge_mah = o.energy_j = kNaN;
  o.battery_used_fraction = o.first_sprint_time_s = o.last_sprint_time_s = kNaN;
  o.winding_limit_time_s = o.winding_loss_j = o.heat_to_ambient_j = kNaN;
  return o;
}

}  // namespace drivesweep
