#include "drivesweep/model/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drivesweep/model/euler_motion.hpp"
#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/metrics_match.hpp"
#include "drivesweep/model/physical_metrics.hpp"
#include "drivesweep/model/torque_curve.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

using M = Metric;
constexpr std::array<MetricInfo, kMetricCount> kMetrics{{
    {M::k_sys_front_m_per_rad, "k_sys_front_m_per_rad", "K front m/rad", false, "m/rad",
     "Front axle's travel per motor radian, r_fw / (G R_f) (eq. 14); the motion uses it"},
    {M::k_sys_rear_m_per_rad, "k_sys_rear_m_per_rad", "K rear m/rad", false, "m/rad",
     "Rear axle's travel per motor radian, r_bw / (G R_b) (eq. 21)"},
    {M::wheel_speed_mismatch_percent, "wheel_speed_mismatch_percent", "mismatch %", false, "%",
     "100 |K_front - K_rear| / K_front: how far the axles are from rolling together (eq. 23)"},
    {M::top_speed_mph, "top_speed_mph", "top mph", false, "mph",
     "No-load top speed K_sys omega_NL (eq. 72)"},
    {M::stall_torque_nm, "stall_torque_nm", "stall N m", false, "N m",
     "Motor stall torque tau_0 = I_lim k_t eta, per side"},
    {M::traction_limit_torque_nm, "traction_limit_torque_nm", "traction N m", false, "N m",
     "Motor torque at which the wheels slip, mu m g K_sys, per side"},
    {M::traction_ratio, "traction_ratio", "traction ratio", false, "",
     "tau_0 / tau_limit: >= 1 means the drive can break traction when pushing"},
    {M::traction_limited_at_stall, "traction_limited_at_stall", "limited at stall", true, "",
     "Whether tau_0 >= tau_limit (yes or no; 1 or 0 in files)"},
    {M::pushing_force_robot_n, "pushing_force_robot_n", "push N", false, "N",
     "Force the robot pushes with at stall, both sides, 2 min(tau_0, tau_limit) / K_sys (eq. 70)"},
    {M::max_accel_g, "max_accel_g", "accel g", false, "g",
     "Acceleration from rest, min(tau_0, tau_limit) K_sys / I_eq (eq. 49)"},
    {M::traction_limited_time_s, "traction_limited_time_s", "limited s", false, "s",
     "How long the drive stays at the traction limit from rest"},
    {M::traction_current_limit_a, "traction_current_limit_a", "traction A", false, "A",
     "Current limit at which the stall torque just equals the traction limit"},
    {M::time_to_distance_s, "time_to_distance_s", "time s", false, "s",
     "Time from rest to the objective's distance (distance_ft or distance_m)"},
    {M::speed_at_end_mph, "speed_at_end_mph", "end mph", false, "mph", "Speed at total_time_s"},
    {M::front_normal_load_n, "front_normal_load_n", "N front", false, "N",
     "Static load on the front wheel, per side (needs p and q)"},
    {M::rear_normal_load_n, "rear_normal_load_n", "N rear", false, "N",
     "Static load on the rear wheel, per side (needs p and q)"},
    {M::peak_battery_current_a, "peak_battery_current_a", "pack peak A", false, "A",
     "Largest pack current over the sprint, M I_b (physical model)", DriveModel::physical},
    {M::min_battery_voltage_v, "min_battery_voltage_v", "pack min V", false, "V",
     "Lowest pack voltage over the sprint, V_oc - M R_b I_b (physical model)",
     DriveModel::physical},
    {M::sprint_charge_mah, "sprint_charge_mah", "charge mAh", false, "mAh",
     "Charge drawn from the pack over the sprint (physical model)", DriveModel::physical},
    {M::sprint_energy_j, "sprint_energy_j", "energy J", false, "J",
     "Energy drawn from the cells over the sprint, internal loss included (physical model)",
     DriveModel::physical},
    {M::sprint_motor_heat_j, "sprint_motor_heat_j", "motor heat J", false, "J",
     "Heat in one motor's windings over the sprint, integral I_p^2 R_m dt (physical model)",
     DriveModel::physical},
    {M::sprint_temperature_rise_k, "sprint_temperature_rise_k", "motor rise K", false, "K",
     "sprint_motor_heat_j / motor_heat_capacity_j_per_k (physical model)", DriveModel::physical},
    {M::front_belt_teeth, "front_belt_teeth", "front belt T", false, "teeth",
     "Length in teeth of the stock front belt closest to the chassis's centre distance (belts)"},
    {M::rear_belt_teeth, "rear_belt_teeth", "rear belt T", false, "teeth",
     "Length in teeth of the stock rear belt closest to the chassis's centre distance (belts)"},
    {M::front_belt_center_error_in, "front_belt_center_error_in", "front belt err in", false, "in",
     "The front belt's exact centre distance minus the chassis's (belts)"},
    {M::rear_belt_center_error_in, "rear_belt_center_error_in", "rear belt err in", false, "in",
     "The rear belt's exact centre distance minus the chassis's (belts)"},
    {M::push_phase_current_a, "push_phase_current_a", "push phase A", false, "A",
     "Phase current pushing an immovable opponent at full throttle, wheels at rest (physical "
     "model)",
     DriveModel::physical},
    {M::push_battery_current_a, "push_battery_current_a", "push pack A", false, "A",
     "Pack current M I_b in that push (physical model)", DriveModel::physical},
    {M::push_time_to_winding_limit_s, "push_time_to_winding_limit_s", "push to limit s", false, "s",
     "Pushing from ambient, the time until the winding reaches its limit (needs the thermal "
     "network and motor_max_winding_temperature_c; none if never)",
     DriveModel::physical},
    {M::turn_force_ratio, "turn_force_ratio", "turn ratio", false, "",
     "Drive torque at rest over the pivot's scrub and rolling torque: at or below 1 the robot "
     "cannot pivot (needs wheelbase_in and track_width_in)",
     DriveModel::physical},
    {M::pivot_turn_rate_deg_per_s, "pivot_turn_rate_deg_per_s", "pivot deg/s", false, "deg/s",
     "Top rate of a pivot in place; 0 when it cannot pivot (needs wheelbase_in and "
     "track_width_in)",
     DriveModel::physical},
    {M::pivot_180_time_s, "pivot_180_time_s", "half turn s", false, "s",
     "Time of a half turn in place from rest; none when it cannot pivot or does not finish "
     "within total_time_s (needs wheelbase_in and track_width_in)",
     DriveModel::physical},
    {M::match_peak_winding_temperature_c, "match_peak_winding_temperature_c", "peak winding C",
     false, "C", "Highest winding temperature over the match (needs a match)",
     DriveModel::physical},
    {M::match_end_winding_temperature_c, "match_end_winding_temperature_c", "end winding C", false,
     "C", "Winding temperature at the match's end (needs a match)", DriveModel::physical},
    {M::match_end_case_temperature_c, "match_end_case_temperature_c", "end case C", false, "C",
     "Motor case temperature at the match's end (needs a match)", DriveModel::physical},
    {M::match_charge_mah, "match_charge_mah", "match mAh", false, "mAh",
     "Charge drawn from the pack over the match (needs a match)", DriveModel::physical},
    {M::match_energy_j, "match_energy_j", "match J", false, "J",
     "Energy drawn from the cells over the match (needs a match)", DriveModel::physical},
    {M::match_battery_used_fraction, "match_battery_used_fraction", "pack used", false, "",
     "match_charge_mah / battery_capacity_mah: the pack's share a match uses (needs a match and "
     "battery_capacity_mah)",
     DriveModel::physical},
    {M::match_sprints, "match_sprints", "sprints", false, "",
     "Sprints completed in the match, one cut by its end not counted (needs a match)",
     DriveModel::physical},
    {M::match_last_sprint_time_s, "match_last_sprint_time_s", "last sprint s", false, "s",
     "Time of the match's last completed sprint, on its hottest motor (needs a match)",
     DriveModel::physical},
    {M::match_winding_limit_time_s, "match_winding_limit_time_s", "to limit s", false, "s",
     "Match time when the winding first reaches motor_max_winding_temperature_c; none if never "
     "(needs a match and that limit)",
     DriveModel::physical},
}};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::span<const MetricInfo> metric_table() noexcept { return kMetrics; }

const MetricInfo& info(Metric m) noexcept { return kMetrics[static_cast<std::size_t>(m)]; }

std::optional<Metric> parse_metric(std::string_view name) noexcept {
  for (const auto& m : kMetrics) {
    if (m.name == name) return m.metric;
  }
  return std::nullopt;
}

std::string_view to_string(Metric m) noexcept { return info(m).name; }

bool computes(DriveModel model, Metric m) noexcept {
  if (is_belt_metric(m)) return false;
  const auto only = info(m).only_in_model;
  return !only || *only == model;
}

Metrics compute_metrics(const Design& d, const SimulationSettings& s,
                        std::optional<double> distance_m, Axle axle) noexcept {
  if (s.model == DriveModel::physical) {
    Metrics m = compute_physical_metrics(d, s, distance_m, axle);
    if (s.match_model_metrics) set_match_model_metrics(d, s, m);
    return m;
  }
  const DriveConstants c = derive_constants(d);
  const MotionConstants mc = motion_constants(d, c, axle);
  const double k = mc.k_sys_m_per_rad;
  const double tau0 = mc.stall_torque_nm;
  const double tau_limit = mc.traction_limit_torque_nm;
  const double applied_at_stall = std::min(tau0, tau_limit);

  Metrics m;
  set_geometry_metrics(d, c, m);
  m[M::top_speed_mph] = units::mph_from_m_per_s(k * mc.no_load_speed_rad_s);  // (72)
  m[M::stall_torque_nm] = tau0;
  m[M::traction_limit_torque_nm] = tau_limit;
  m[M::traction_ratio] = tau0 / tau_limit;
  m[M::traction_limited_at_stall] = tau0 >= tau_limit ? 1.0 : 0.0;
  m[M::pushing_force_robot_n] = 2.0 * applied_at_stall / k;  // both sides, eq. (70) at stall
  m[M::max_accel_g] = applied_at_stall * k / mc.inertia_eq_kg_m2 / units::kStandardGravity;  // (49)
  // The current at which tau_0 = I k_t eta just equals tau_limit (eq. 67 solved for I).
  m[M::traction_current_limit_a] =
      tau_limit / (c.torque_constant_nm_per_a * d.drivetrain_efficiency);

  const TorqueSpeedCurve curve = clamped_motor_curve(tau0, mc.no_load_speed_rad_s, tau_limit);
  const ExactMotion exact(curve, mc.inertia_eq_kg_m2, k);
  m[M::traction_limited_time_s] = exact.flat_first_segment_time();

  double time_to_distance = kNaN;
  double speed_at_end = 0.0;
  if (s.method == Method::exact) {
    if (distance_m) time_to_distance = exact.time_to_distance(*distance_m);
    speed_at_end = exact.speed_at(s.total_time_s);
  } else {
    const EulerSummary e = run_euler(mc, s, distance_m.value_or(0.0));
    if (distance_m) time_to_distance = e.time_to_distance_s;
    speed_at_end = e.speed_at_end_m_per_s;
  }
  if (time_to_distance > s.total_time_s) time_to_distance = kInf;
  m[M::time_to_distance_s] = time_to_distance;
  m[M::speed_at_end_mph] = units::mph_from_m_per_s(speed_at_end);
  for (std::size_t i = kSpecMetricCount; i < kMetricCount; ++i) m.values[i] = kNaN;
  return m;
}

void set_geometry_metrics(const Design& d, const DriveConstants& c, Metrics& m) noexcept {
  m[M::k_sys_front_m_per_rad] = c.k_sys_front_m_per_rad;
  m[M::k_sys_rear_m_per_rad] = c.k_sys_rear_m_per_rad;
  m[M::wheel_speed_mismatch_percent] = wheel_speed_mismatch_percent(c);
  m[M::front_normal_load_n] = kNaN;
  m[M::rear_normal_load_n] = kNaN;
  if (d.has_cog()) {
    const NormalLoads n = normal_loads(d, c);
    m[M::front_normal_load_n] = n.front_n;
    m[M::rear_normal_load_n] = n.rear_n;
  }
  // The belts' and the match model's: set by those who compute them.
  for (std::size_t i = kFirstBeltMetric; i < kMetricCount; ++i) m.values[i] = kNaN;
}

}  // namespace drivesweep
