#pragma once
// The physical model's rule on a battery current limit B (docs/physical-model.md), worded for a
// message with the values that decide it: B < V_oc / (M R_b), so that V_oc - M R_b B > 0.

#include <string>

namespace drivesweep {

// "must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = 22.2 / (4 x 0.05)
// = 111 A: V_oc - M R_b B must be > 0".
[[nodiscard]] std::string battery_limit_rule(double battery_voltage_v, double motors_per_side,
                                             double battery_resistance_ohm);

}  // namespace drivesweep
