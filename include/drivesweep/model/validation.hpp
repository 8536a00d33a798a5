#pragma once
// Physical-range checks of a design and of the simulation settings (style: Options::validate).

#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// A value outside the range its rule allows.
struct RangeProblem {
  std::string field;  // parameter or setting name, e.g. "front_pulley_teeth", "time_step_s"
  double value = 0;
  std::string rule;  // "must be > 0"
};

// Every parameter against its rule (parameters.hpp); p and q only when given, and p + q > 0.
[[nodiscard]] std::vector<RangeProblem> validate(const Design& d);
// time_step_s > 0, total_time_s > 0, time_step_s <= total_time_s.
[[nodiscard]] std::vector<RangeProblem> validate(const SimulationSettings& s);

}  // namespace drivesweep
