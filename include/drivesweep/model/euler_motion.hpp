#pragma once
// The spec calculator's explicit Euler loop, eqs. (74)-(79), reproduced exactly: the clamp
// min(max(tau_pot, 0), tau_limit), one row per step written before the update, and the loop
// `while t <= t_end` with `t += dt` accumulated as the calculator does. Unlike the calculator it
// has no max(I_eq, 1e-5) guard: inputs are validated instead (see docs/spec-model.md).

#include <cmath>
#include <cstddef>
#include <limits>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// The calculator labels a step "LIMIT" when tau_m >= tau_limit - 0.01 N m (footnote 5).
inline constexpr double kLimitStatusToleranceNm = 0.01;

struct EulerRow {
  double time_s = 0;              // t_n
  double speed_m_per_s = 0;       // v_n
  double accel_m_per_s2 = 0;      // a_n, eq. (76)
  double force_n = 0;             // F_n = tau_m / K_sys, eq. (70)
  double torque_nm = 0;           // tau_m, eq. (75)
  double distance_m = 0;          // x_n (see run_euler)
  bool traction_limited = false;  // the "LIMIT" status
  // The physical model's currents (physical_euler.hpp); NaN in the spec model.
  double phase_current_a = std::numeric_limits<double>::quiet_NaN();  // I_p, one motor
  double pack_current_a = std::numeric_limits<double>::quiet_NaN();   // M I_b
  double pack_voltage_v = std::numeric_limits<double>::quiet_NaN();   // V_oc - M R_b I_b
};

struct EulerSummary {
  double time_to_distance_s = std::numeric_limits<double>::infinity();  // not reached by t_end
  double speed_at_end_m_per_s = 0;  // v of the last row (t_n <= t_end)
  double distance_at_end_m = 0;
  std::size_t rows = 0;
};

// Runs the loop and hands every row to sink(const EulerRow&). Distance is integrated with the
// trapezoid rule, the exact integral of the speed the Euler step implies (constant acceleration
// a_n over the step); the time to distance_m is interpolated inside its step on that parabola.
template <class RowSink>
EulerSummary run_euler(const MotionConstants& c, const SimulationSettings& s, double distance_m,
                       RowSink&& sink) {
  EulerSummary out;
  const double dt = s.time_step_s;
  double time = 0.0, omega_m = 0.0, vel = 0.0, dist = 0.0;
  while (time <= s.total_time_s) {
    const double torque_pot =
        c.stall_torque_nm * (1.0 - (omega_m / c.no_load_speed_rad_s));  // (74)
    const double torque_m =
        std::fmin(std::fmax(torque_pot, 0.0), c.traction_limit_torque_nm);     // (75)
    const double accel = (torque_m * c.k_sys_m_per_rad) / c.inertia_eq_kg_m2;  // (76)
    const double alpha_m = torque_m / c.inertia_eq_kg_m2;                      // (76)
    EulerRow row{time,
                 vel,
                 accel,
                 torque_m / c.k_sys_m_per_rad,
                 torque_m,
                 dist,
                 torque_m >= c.traction_limit_torque_nm - kLimitStatusToleranceNm};
    sink(static_cast<const EulerRow&>(row));
    ++out.rows;
    out.speed_at_end_m_per_s = vel;
    out.distance_at_end_m = dist;
    omega_m += alpha_m * dt;                              // (77)
    const double next_vel = omega_m * c.k_sys_m_per_rad;  // (78)
    const double next_dist = dist + 0.5 * (vel + next_vel) * dt;
    if (out.time_to_distance_s == std::numeric_limits<double>::infinity() &&
        next_dist >= distance_m && distance_m > 0.0) {
      const double rest = distance_m - dist;
      const double tau = 2.0 * rest / (vel + std::sqrt(vel * vel + 2.0 * accel * rest));
      if (time + tau <= s.total_time_s) out.time_to_distance_s = time + tau;
    }
    vel = next_vel;
    dist = next_dist;
    time += dt;  // (79)
  }
  return out;
}

// The same loop with no rows kept.
[[nodiscard]] inline EulerSummary run_euler(const MotionConstants& c, const SimulationSettings& s,
                                            double distance_m) {
  return run_euler(c, s, distance_m, [](const EulerRow&) {});
}

}  // namespace drivesweep
