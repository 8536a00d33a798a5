#include "drivesweep/model/validation.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {
namespace {
// Bounds the Euler loop's work (and a CSV's size) for any accepted input.
constexpr double kMaxEulerSteps = 1e7;
}  // namespace

bool battery_limit_leaves_voltage(double battery_voltage_v, double motors_per_side,
                                  double battery_resistance_ohm,
                                  double battery_current_limit_a) noexcept {
  return battery_voltage_v -
             2.0 * motors_per_side * battery_resistance_ohm * battery_current_limit_a >
         0.0;
}

std::vector<RangeProblem> validate(const Design& d, DriveModel model) {
  std::vector<RangeProblem> out;
  for (const ParameterInfo& p : parameter_table()) {
    const double value = d.*p.member;
    if (!uses(model, p) || is_not_given(p, value)) continue;
    if (std::string rule = parameter_rule_violation(p, value); !rule.empty()) {
      out.push_back({std::string(p.name), value, std::move(rule)});
    }
  }
  // Between parameters, once each meets its own rule.
  if (out.empty() && model == DriveModel::physical && d.has_battery_current_limit() &&
      !battery_limit_leaves_voltage(d.battery_voltage_v, d.motors_per_side,
                                    d.battery_resistance_ohm, d.esc_battery_current_limit_a)) {
    out.push_back({"esc_battery_current_limit_a", d.esc_battery_current_limit_a,
                   std::string(kBatteryLimitRule)});
  }
  if (out.empty() && model == DriveModel::physical && d.has_winding_limit() &&
      !(d.motor_max_winding_temperature_c > d.ambient_temperature_c)) {
    char ambient[32];
    std::snprintf(ambient, sizeof ambient, "%.6g", d.ambient_temperature_c);
    out.push_back({"motor_max_winding_temperature_c", d.motor_max_winding_temperature_c,
                   std::string("must be > ambient_temperature_c (") + ambient + " C)"});
  }
  const bool p_given = !(d.cog_from_rear_contact_in < 0.0);
  const bool q_given = !(d.cog_to_front_contact_in < 0.0);
  if (p_given != q_given) {
    out.push_back({p_given ? "cog_to_front_contact_in" : "cog_from_rear_contact_in",
                   p_given ? d.cog_to_front_contact_in : d.cog_from_rear_contact_in,
                   "must be given with the other of cog_from_rear_contact_in and "
                   "cog_to_front_contact_in"});
  }
  if (d.has_cog() && !(d.cog_from_rear_contact_in + d.cog_to_front_contact_in > 0.0)) {
    out.push_back({"cog_to_front_contact_in", d.cog_to_front_contact_in,
                   "cog_from_rear_contact_in + cog_to_front_contact_in must be > 0"});
  }
  return out;
}

std::vector<RangeProblem> validate(const SimulationSettings& s) {
  std::vector<RangeProblem> out;
  const bool dt_ok = std::isfinite(s.time_step_s) && s.time_step_s > 0.0;
  const bool end_ok = std::isfinite(s.total_time_s) && s.total_time_s > 0.0;
  if (!dt_ok) out.push_back({"time_step_s", s.time_step_s, "must be > 0"});
  if (!end_ok) out.push_back({"total_time_s", s.total_time_s, "must be > 0"});
  if (dt_ok && end_ok && s.time_step_s > s.total_time_s) {
    out.push_back({"time_step_s", s.time_step_s, "must be <= total_time_s"});
  } else if (dt_ok && end_ok && s.total_time_s / s.time_step_s > kMaxEulerSteps) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", s.total_time_s);
    std::string total = buffer;
    if (const auto plus = total.find("e+"); plus != std::string::npos) total.erase(plus + 1, 1);
    out.push_back({"time_step_s", s.time_step_s,
                   "must give at most 1e7 steps over total_time_s = " + total +
                       " (total_time_s / time_step_s)"});
  }
  return out;
}

}  // namespace drivesweep
