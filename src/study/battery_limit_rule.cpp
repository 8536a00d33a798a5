#include "drivesweep/study/battery_limit_rule.hpp"

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::string battery_limit_rule(double battery_voltage_v, double motors_per_side,
                               double battery_resistance_ohm) {
  const double motors = 2.0 * motors_per_side;
  return "must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = " +
         format_value(battery_voltage_v) + " / (" + format_value(motors) + " x " +
         format_value(battery_resistance_ohm) +
         ") = " + format_significant(battery_voltage_v / (motors * battery_resistance_ohm), 6) +
         " A: V_oc - M R_b B must be > 0";
}

}  // namespace drivesweep
