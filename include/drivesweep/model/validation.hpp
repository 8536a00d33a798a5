#pragma once
// Physical-range checks of a design and of the simulation settings (style: Options::validate).

#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// A value outside the range its rule allows.
struct RangeProblem {
  std::string field;  // parameter or setting name, e.g. "front_pulley_teeth", "time_step_s"
  double value = 0;
  std::string rule;  // "must be > 0"
};

// Every parameter the model uses against its rule (parameters.hpp), the optional ones only when
// given; p and q both or neither, and p + q > 0. The physical model also needs its motor's
// resistance and, with a battery current limit B, V_oc - M R_b B > 0 (docs/physical-model.md), and
// a winding limit T_max, when given, above the ambient T_a (docs/match-model.md).
[[nodiscard]] std::vector<RangeProblem> validate(const Design& d,
                                                 DriveModel model = DriveModel::spec);
// The physical model's condition on a battery current limit: the open-circuit voltage less the
// sag of every motor's ESC drawing B, V_oc - 2 n R_b B, is above 0.
[[nodiscard]] bool battery_limit_leaves_voltage(double battery_voltage_v, double motors_per_side,
                                                double battery_resistance_ohm,
                                                double battery_current_limit_a) noexcept;
// The rule as validate() words it; study/battery_limit_rule.hpp words it with the values.
inline constexpr std::string_view kBatteryLimitRule =
    "must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm): V_oc - M R_b B "
    "must be > 0";
// time_step_s > 0, total_time_s > 0, time_step_s <= total_time_s.
[[nodiscard]] std::vector<RangeProblem> validate(const SimulationSettings& s);

}  // namespace drivesweep
