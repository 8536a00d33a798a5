#include "drivesweep/report/plot_labels.hpp"

#include <array>
#include <string_view>
#include <utility>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

struct Suffix {
  std::string_view suffix;
  std::string_view unit;
};
// Longest first: "_rpm_per_volt" before "_v".
constexpr std::array kSuffixes{
    Suffix{"_rpm_per_volt", "rpm/V"},
    Suffix{"_k_per_w", "K/W"},
    Suffix{"_j_per_k", "J/K"},
    Suffix{"_per_k", "1/K"},
    Suffix{"_mah", "mAh"},
    Suffix{"_ohm", "ohm"},
    Suffix{"_kg_m2", "kg m^2"},
    Suffix{"_teeth", "teeth"},
    Suffix{"_lb", "lb"},
    Suffix{"_in", "in"},
    Suffix{"_a", "A"},
    Suffix{"_c", "C"},
    Suffix{"_v", "V"},
};

using M = Metric;
constexpr std::array<std::pair<Metric, std::string_view>, kMetricCount> kMetricLabels{{
    {M::k_sys_front_m_per_rad, "front K_sys (m/rad)"},
    {M::k_sys_rear_m_per_rad, "rear K_sys (m/rad)"},
    {M::wheel_speed_mismatch_percent, "wheel-speed mismatch (%)"},
    {M::top_speed_mph, "top speed (mph)"},
    {M::stall_torque_nm, "stall torque per side (N m)"},
    {M::traction_limit_torque_nm, "traction-limit torque per side (N m)"},
    {M::traction_ratio, "traction ratio (stall / traction-limit torque)"},
    {M::traction_limited_at_stall, "traction-limited at stall (0 = no, 1 = yes)"},
    {M::pushing_force_robot_n, "pushing force, whole robot (N)"},
    {M::max_accel_g, "max acceleration (g)"},
    {M::traction_limited_time_s, "time traction-limited (s)"},
    {M::traction_current_limit_a, "current limit that just breaks traction (A)"},
    {M::time_to_distance_s, "time to distance (s)"},
    {M::speed_at_end_mph, "speed at the end (mph)"},
    {M::front_normal_load_n, "front normal load per side (N)"},
    {M::rear_normal_load_n, "rear normal load per side (N)"},
    {M::peak_battery_current_a, "peak pack current (A)"},
    {M::min_battery_voltage_v, "lowest pack voltage (V)"},
    {M::sprint_charge_mah, "charge per sprint (mAh)"},
    {M::sprint_energy_j, "energy per sprint (J)"},
    {M::sprint_motor_heat_j, "winding heat per sprint, one motor (J)"},
    {M::sprint_temperature_rise_k, "winding temperature rise per sprint (K)"},
    {M::front_belt_teeth, "front belt length (teeth)"},
    {M::rear_belt_teeth, "rear belt length (teeth)"},
    {M::front_belt_center_error_in, "front belt centre-distance error (in)"},
    {M::rear_belt_center_error_in, "rear belt centre-distance error (in)"},
    {M::push_phase_current_a, "phase current pushing (A)"},
    {M::push_battery_current_a, "pack current pushing (A)"},
    {M::push_time_to_winding_limit_s, "pushing time to the winding limit (s)"},
    {M::turn_force_ratio, "pivot force ratio (drive / scrub)"},
    {M::pivot_turn_rate_deg_per_s, "pivot turn rate (deg/s)"},
    {M::pivot_180_time_s, "half-turn time (s)"},
    {M::match_peak_winding_temperature_c, "peak winding temperature over the match (C)"},
    {M::match_end_winding_temperature_c, "winding temperature at the match's end (C)"},
    {M::match_end_case_temperature_c, "case temperature at the match's end (C)"},
    {M::match_charge_mah, "charge per match (mAh)"},
    {M::match_energy_j, "energy per match (J)"},
    {M::match_battery_used_fraction, "pack share used per match"},
    {M::match_sprints, "sprints per match"},
    {M::match_last_sprint_time_s, "last sprint's time in the match (s)"},
    {M::match_winding_limit_time_s, "match time to the winding limit (s)"},
}};

std::string words(std::string_view name) {
  std::string s(name);
  for (char& c : s) c = c == '_' ? ' ' : c;
  return s;
}

// "top speed (mph)" -> "top speed".
std::string without_unit(const std::string& label) {
  const std::size_t at = label.rfind(" (");
  return at == std::string::npos ? label : label.substr(0, at);
}

std::string parameter_label(std::string_view name) {
  for (const Suffix& s : kSuffixes) {
    if (name.size() > s.suffix.size() && name.ends_with(s.suffix)) {
      return words(name.substr(0, name.size() - s.suffix.size())) + " (" + std::string(s.unit) +
             ")";
    }
  }
  return words(name) + " (dimensionless)";
}

std::string metric_label(Metric m, const Study& study) {
  if (m == M::time_to_distance_s && study.distance_m) {
    return "time to " + format_significant(*study.distance_m / units::kMetresPerFoot, 4) +
           " ft (s)";
  }
  if (m == M::speed_at_end_mph) {
    return "speed at " + format_value(study.simulation.total_time_s) + " s (mph)";
  }
  for (const auto& [metric, label] : kMetricLabels) {
    if (metric == m) return std::string(label);
  }
  return std::string(to_string(m));
}

}  // namespace

std::string axis_label(const ParameterInfo& p, bool with_unit) {
  // A count (motors per side) is a number of things, not a dimensionless ratio.
  if (p.is_integer && p.unit.empty()) return words(p.name);
  const std::string label = parameter_label(p.name);
  return with_unit ? label : without_unit(label);
}

std::string axis_label(Metric m, const Study& study, bool with_unit) {
  const std::string label = metric_label(m, study);
  return with_unit ? label : without_unit(label);
}

std::string with_unit(Metric m, const Study& study, const std::string& value) {
  const std::string label = metric_label(m, study);
  const std::size_t open = label.rfind(" (");
  if (open == std::string::npos || label.back() != ')') return value;
  const std::string unit = label.substr(open + 2, label.size() - open - 3);
  // Only short units ("s", "N m", "mph"), not explanations like "0 = no, 1 = yes".
  return unit.size() <= 6 ? value + " " + unit : value;
}

}  // namespace drivesweep
