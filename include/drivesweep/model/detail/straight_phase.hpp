#pragma once
// The two phases of motion on a straight stretch of a torque-speed curve (spec eqs. 57-59),
// shared by ExactMotion (the spec model's curve) and PhysicalMotion (the physical model's):
// constant acceleration alpha, and the exponential approach
// omega(tau) = w* - (w* - w0) exp(-tau / T) to the speed w* where the line's torque is 0.

#include <cmath>

#include "drivesweep/model/detail/exponential_time_solve.hpp"
#include "drivesweep/model/detail/portable_exp.hpp"

namespace drivesweep::straight_phase {

// u + expm1(-u): both forms are exact in exact arithmetic, but the direct one cancels for small
// u, so below 1 the series is summed.
[[nodiscard]] inline double excess_over_exponential(double u) noexcept {
  return u >= 1.0 ? u + std::expm1(-u) : time_solve::excess_series(u);
}

// The time at constant acceleration alpha from omega0 to turn `remaining` radians:
// w0 tau + alpha tau^2 / 2 = remaining, in the form without cancellation.
[[nodiscard]] inline double accel_time_to_angle(double omega0, double alpha,
                                                double remaining) noexcept {
  return 2.0 * remaining / (omega0 + std::sqrt(omega0 * omega0 + 2.0 * alpha * remaining));
}

// The same from decay = exp(-tau / T), for a caller that needs that factor too.
[[nodiscard]] inline double speed_after_decay(double omega0, double target, double decay) noexcept {
  return target - (target - omega0) * decay;
}
[[nodiscard]] inline double exponential_speed(double omega0, double target, double time_constant,
                                              double tau) noexcept {
  return speed_after_decay(omega0, target, portable_exp(-tau / time_constant));
}

// Angle turned tau into an exponential phase: the integral of w* - (w* - w0) exp(-tau/T),
// written as w0 tau + (w* - w0) T (u + expm1(-u)) with u = tau/T so that no terms cancel.
[[nodiscard]] inline double exponential_angle(double omega0, double target, double time_constant,
                                              double tau) noexcept {
  return omega0 * tau +
         (target - omega0) * time_constant * excess_over_exponential(tau / time_constant);
}

// u = tau / T at which an exponential phase has turned `remaining` more radians: eq. (59)
// solved for the time (exponential_time_solve.hpp).
[[nodiscard]] inline double exponential_time_to_angle(double omega0, double target,
                                                      double time_constant,
                                                      double remaining) noexcept {
  const double beta = (target - omega0) / target;
  const double a = remaining / (time_constant * target);
  const auto start = time_solve::start(beta, a);
  double u = start.u;
  if (start.is_the_root) return u;
  for (int i = 0; i < time_solve::kMaxNewtonSteps; ++i) {
    const auto step = time_solve::newton_step(u, beta, a);
    if (!step.moved) break;
    u = step.u;
    if (step.converged) break;
  }
  return u;
}

}  // namespace drivesweep::straight_phase
