#include "drivesweep/model/physical_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_euler.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/sprint_integrals.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

using M = Metric;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCoulombsPerMilliampHour = 3.6;

// The metrics of the curve at rest (stall, traction, pushing force, acceleration).
void curve_metrics(const PhysicalCurve& curve, Metrics& m) noexcept {
  const PhysicalConstants& c = curve.constants();
  const double k = c.k_sys_m_per_rad;
  const double stall = curve.stall_torque();
  const double tau_limit = c.traction_limit_torque_nm;
  m[M::top_speed_mph] = units::mph_from_m_per_s(k * curve.top_speed_rad_s());
  m[M::stall_torque_nm] = stall;
  m[M::traction_limit_torque_nm] = tau_limit;
  m[M::traction_ratio] = stall / tau_limit;
  m[M::traction_limited_at_stall] = stall >= tau_limit ? 1.0 : 0.0;
  m[M::pushing_force_robot_n] = 2.0 * std::min(stall, tau_limit) / k;  // both sides, at stall
  m[M::max_accel_g] =
      std::max(curve.net_torque_at_rest(), 0.0) * k / c.inertia_eq_kg_m2 / units::kStandardGravity;
  // The phase limit at which tau_drive at rest just equals tau_limit.
  m[M::traction_current_limit_a] = curve.traction_current();
}

void sprint_metrics(const Design& d, const SprintTotals& t, Metrics& m) noexcept {
  m[M::peak_battery_current_a] = t.peak_pack_current_a;
  m[M::min_battery_voltage_v] = t.min_pack_voltage_v;
  m[M::sprint_charge_mah] = t.charge_c / kCoulombsPerMilliampHour;
  m[M::sprint_energy_j] = t.energy_j;
  m[M::sprint_motor_heat_j] = t.motor_heat_j;
  m[M::sprint_temperature_rise_k] =
      d.has_heat_capacity() ? t.motor_heat_j / d.motor_heat_capacity_j_per_k : kNaN;
}

}  // namespace

Metrics compute_physical_metrics(const Design& d, const SimulationSettings& s,
                                 std::optional<double> distance_m, Axle axle) noexcept {
  const DriveConstants dc = derive_constants(d);
  const PhysicalCurve curve(physical_constants(d, dc, axle));
  const PhysicalMotion motion(curve);
  Metrics m;
  set_geometry_metrics(d, dc, m);
  curve_metrics(curve, m);
  m[M::traction_limited_time_s] = motion.traction_limited_time();

  double time_to_distance = kNaN;
  double speed_at_end = 0.0;
  SprintTotals sprint;
  if (s.method == Method::exact) {
    // Each instant's arc point is solved once, for the speed, the time and the sprint there.
    const PhysicalMotion::Instant end_of_run = motion.instant_at_time(s.total_time_s);
    PhysicalMotion::Instant at_distance = end_of_run;
    if (distance_m) {
      at_distance = motion.instant_at_distance(*distance_m);
      time_to_distance = at_distance.t_s;
    }
    speed_at_end = motion.speed_at(end_of_run);
    const bool reached = distance_m && time_to_distance <= s.total_time_s;
    sprint = sprint_totals(motion, reached ? at_distance : end_of_run);
  } else {
    const PhysicalEulerSummary e = run_physical_euler(curve, s, distance_m.value_or(0.0));
    if (distance_m) time_to_distance = e.motion.time_to_distance_s;
    speed_at_end = e.motion.speed_at_end_m_per_s;
    sprint = e.sprint;
  }
  if (time_to_distance > s.total_time_s) time_to_distance = kInf;
  m[M::time_to_distance_s] = time_to_distance;
  m[M::speed_at_end_mph] = units::mph_from_m_per_s(speed_at_end);
  sprint_metrics(d, sprint, m);
  return m;
}

}  // namespace drivesweep
