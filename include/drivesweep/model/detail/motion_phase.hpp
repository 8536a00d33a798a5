#pragma once
// What the phases of ExactMotion and PhysicalMotion have in common: a phase on a straight
// stretch of the curve (constant acceleration, eq. 57, or the exponential approach, eqs. 58-59)
// or one that holds its speed, and the search for the phase that holds a time. `Phase` is
// either motion's: its `kind` has constant_accel, exponential and hold, and it has t_start_s,
// duration_s, omega_start, angle_start, alpha, omega_target and time_constant_s. A kind of its own
// (the physical model's battery arc) is its motion's to handle before these are called.

#include <array>
#include <cstddef>
#include <limits>

#include "drivesweep/model/detail/straight_phase.hpp"

namespace drivesweep::motion_phase {

// Sets a phase's kind and where it starts, lasting forever until its caller says otherwise.
template <class Phase>
void start(Phase& p, decltype(p.kind) kind, double t_s, double omega, double angle) noexcept {
  p.kind = kind;
  p.t_start_s = t_s;
  p.omega_start = omega;
  p.angle_start = angle;
  p.duration_s = std::numeric_limits<double>::infinity();
}

// The phase that holds time t_s: the last of the first `count` to start at or before it.
template <class Phase, std::size_t N>
[[nodiscard]] const Phase& at_time(const std::array<Phase, N>& phases, std::size_t count,
                                   double t_s) noexcept {
  std::size_t i = 0;
  while (i + 1 < count && t_s >= phases[i + 1].t_start_s) ++i;
  return phases[i];
}

// The motor speed tau after the phase's start.
template <class Phase>
[[nodiscard]] double speed_in(const Phase& p, double tau) noexcept {
  using Kind = decltype(p.kind);
  if (p.kind == Kind::constant_accel) return p.omega_start + p.alpha * tau;
  if (p.kind == Kind::exponential) {
    return straight_phase::exponential_speed(p.omega_start, p.omega_target, p.time_constant_s, tau);
  }
  return p.omega_start;
}

// The angle turned since rest, tau after the phase's start.
template <class Phase>
[[nodiscard]] double angle_in(const Phase& p, double tau) noexcept {
  using Kind = decltype(p.kind);
  if (p.kind == Kind::constant_accel) {
    return p.angle_start + p.omega_start * tau + 0.5 * p.alpha * tau * tau;
  }
  if (p.kind == Kind::exponential) {
    return p.angle_start +
           straight_phase::exponential_angle(p.omega_start, p.omega_target, p.time_constant_s, tau);
  }
  return p.angle_start + p.omega_start * tau;
}

// The time from the phase's start to the angle turned since rest; +infinity when a held phase
// never turns it.
template <class Phase>
[[nodiscard]] double time_to_angle(const Phase& p, double angle) noexcept {
  using Kind = decltype(p.kind);
  const double remaining = angle - p.angle_start;
  if (p.kind == Kind::constant_accel) {
    return straight_phase::accel_time_to_angle(p.omega_start, p.alpha, remaining);
  }
  if (p.kind == Kind::exponential) {
    return p.time_constant_s * straight_phase::exponential_time_to_angle(
                                   p.omega_start, p.omega_target, p.time_constant_s, remaining);
  }
  return p.omega_start > 0.0 ? remaining / p.omega_start : std::numeric_limits<double>::infinity();
}

}  // namespace drivesweep::motion_phase
