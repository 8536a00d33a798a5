#pragma once
// The physical model stepped by explicit Euler in the spec calculator's loop shape (eqs. 76-79,
// as run_euler): the net torque of the physical curve at the step's speed, one row per step
// written before the update, `while t <= t_end` with `t += dt` accumulated, the distance by the
// trapezoid rule and the time to a distance interpolated inside its step. The sprint's integrals
// are the steps' sums (each step's currents held over it), up to the time to the distance or
// t_end. For cross-checks of the exact method: it converges to it at first order in dt.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "drivesweep/model/euler_motion.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/model/sprint_integrals.hpp"

namespace drivesweep {

struct PhysicalEulerSummary {
  EulerSummary motion;
  SprintTotals sprint;
};

template <class RowSink>
PhysicalEulerSummary run_physical_euler(const PhysicalCurve& curve, const SimulationSettings& s,
                                        double distance_m, RowSink&& sink) {
  const PhysicalConstants& c = curve.constants();
  const double k = c.k_sys_m_per_rad;
  const double dt = s.time_step_s;
  PhysicalEulerSummary out;
  EulerSummary& e = out.motion;
  double esc_charge = 0.0, peak_esc = 0.0, heat = 0.0;
  bool in_sprint = true;
  double time = 0.0, omega_m = 0.0, vel = 0.0, dist = 0.0;
  while (time <= s.total_time_s) {
    double net = curve.net_torque(omega_m);
    if (omega_m <= 0.0 && net < 0.0) net = 0.0;  // at rest: the floor holds the robot
    const double applied = curve.applied_torque(omega_m);
    const double accel = (net * k) / c.inertia_eq_kg_m2;  // (76)
    const double alpha_m = net / c.inertia_eq_kg_m2;      // (76)
    const double phase_current = curve.phase_current(omega_m);
    const PackDraw draw = curve.pack_draw(omega_m);
    EulerRow row{time,
                 vel,
                 accel,
                 applied / k,
                 applied,
                 dist,
                 applied >= c.traction_limit_torque_nm - kLimitStatusToleranceNm,
                 phase_current,
                 draw.pack_current_a,
                 draw.pack_voltage_v};
    sink(static_cast<const EulerRow&>(row));
    ++e.rows;
    e.speed_at_end_m_per_s = vel;
    e.distance_at_end_m = dist;
    omega_m += alpha_m * dt;              // (77)
    const double next_vel = omega_m * k;  // (78)
    const double next_dist = dist + 0.5 * (vel + next_vel) * dt;
    double held = std::min(dt, s.total_time_s - time);  // this step's share of the sprint
    if (e.time_to_distance_s == std::numeric_limits<double>::infinity() &&
        next_dist >= distance_m && distance_m > 0.0) {
      const double rest = distance_m - dist;
      const double tau = 2.0 * rest / (vel + std::sqrt(vel * vel + 2.0 * accel * rest));
      if (time + tau <= s.total_time_s) {
        e.time_to_distance_s = time + tau;
        held = tau;
      }
    }
    if (in_sprint) {
      peak_esc = std::max(peak_esc, draw.esc_current_a);
      esc_charge += draw.esc_current_a * held;
      heat += phase_current * phase_current * c.motor_resistance_ohm * held;
      in_sprint = e.time_to_distance_s == std::numeric_limits<double>::infinity();
    }
    vel = next_vel;
    dist = next_dist;
    time += dt;  // (79)
  }
  out.sprint = sprint_totals_of_esc(c, esc_charge, peak_esc, heat);
  return out;
}

// The same loop with no rows kept.
[[nodiscard]] inline PhysicalEulerSummary run_physical_euler(const PhysicalCurve& curve,
                                                             const SimulationSettings& s,
                                                             double distance_m) {
  return run_physical_euler(curve, s, distance_m, [](const EulerRow&) {});
}

}  // namespace drivesweep
