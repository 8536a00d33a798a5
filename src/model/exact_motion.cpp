#include "drivesweep/model/exact_motion.hpp"

#include <cmath>
#include <limits>

namespace drivesweep {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// u + expm1(-u) = u^2/2! - u^3/3! + ...: both forms are exact in exact arithmetic, but the
// direct one cancels for small u, so below 1 the series is summed (20 terms: the next is below
// 1e-16 of the sum).
double excess_over_exponential(double u) noexcept {
  if (u >= 1.0) return u + std::expm1(-u);
  double term = u * u / 2.0;
  double sum = 0.0;
  for (int k = 3; k <= 22; ++k) {
    sum += term;
    term *= -u / k;
  }
  return sum;
}
}  // namespace

// Angle turned tau into an exponential phase: the integral of w* - (w* - w0) exp(-tau/T),
// written as w0 tau + (w* - w0) T (u + expm1(-u)) with u = tau/T so that no terms cancel.
double ExactMotion::exponential_angle(const Phase& p, double tau) noexcept {
  return p.omega_start * tau + (p.omega_target - p.omega_start) * p.time_constant_s *
                                   excess_over_exponential(tau / p.time_constant_s);
}

void ExactMotion::push(const Phase& p) noexcept { phases_[count_++] = p; }

ExactMotion::ExactMotion(const TorqueSpeedCurve& curve, double inertia_eq_kg_m2,
                         double k_sys_m_per_rad) noexcept
    : inertia_(inertia_eq_kg_m2), k_sys_(k_sys_m_per_rad) {
  double t = 0.0;
  double omega = 0.0;
  double angle = 0.0;
  first_flat_ = curve.size() > 0 && curve[0].slope_nm_s_per_rad == 0.0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const TorqueSegment& s = curve[i];
    if (omega >= s.omega_end_rad_s) continue;
    if (!(s.torque_at(omega) > 0.0)) break;  // no torque here: the speed holds
    Phase p{};
    p.t_start_s = t;
    p.omega_start = omega;
    p.angle_start = angle;
    if (s.slope_nm_s_per_rad == 0.0) {
      // Constant torque: constant acceleration alpha = tau / I_eq (eq. 57).
      p.kind = Kind::constant_accel;
      p.alpha = s.torque_at_zero_nm / inertia_;
      p.duration_s = (s.omega_end_rad_s - omega) / p.alpha;
    } else {
      // I dw/dt = a + b w: w(tau) = w* - (w* - w0) exp(-tau / T), w* = -a/b, T = I / |b|.
      p.kind = Kind::exponential;
      p.omega_target = -s.torque_at_zero_nm / s.slope_nm_s_per_rad;
      p.time_constant_s = -inertia_ / s.slope_nm_s_per_rad;
      p.duration_s = p.omega_target > s.omega_end_rad_s
                         ? p.time_constant_s * std::log((p.omega_target - omega) /
                                                        (p.omega_target - s.omega_end_rad_s))
                         : kInf;
    }
    push(p);
    if (p.duration_s == kInf) return;
    t += p.duration_s;
    omega = s.omega_end_rad_s;
    angle = angle_after(p, p.duration_s);
  }
  Phase hold{};
  hold.kind = Kind::hold;
  hold.t_start_s = t;
  hold.duration_s = kInf;
  hold.omega_start = omega;
  hold.angle_start = angle;
  push(hold);
}

const ExactMotion::Phase& ExactMotion::phase_at(double t_s) const noexcept {
  std::size_t i = 0;
  while (i + 1 < count_ && t_s >= phases_[i + 1].t_start_s) ++i;
  return phases_[i];
}

double ExactMotion::omega_after(const Phase& p, double tau) noexcept {
  switch (p.kind) {
    case Kind::constant_accel:
      return p.omega_start + p.alpha * tau;
    case Kind::exponential:
      return p.omega_target - (p.omega_target - p.omega_start) * std::exp(-tau / p.time_constant_s);
    case Kind::hold:
      break;
  }
  return p.omega_start;
}

double ExactMotion::angle_after(const Phase& p, double tau) noexcept {
  switch (p.kind) {
    case Kind::constant_accel:
      return p.angle_start + p.omega_start * tau + 0.5 * p.alpha * tau * tau;
    case Kind::exponential:
      return p.angle_start + exponential_angle(p, tau);
    case Kind::hold:
      break;
  }
  return p.angle_start + p.omega_start * tau;
}

double ExactMotion::time_to_angle(const Phase& p, double angle) noexcept {
  const double remaining = angle - p.angle_start;
  switch (p.kind) {
    case Kind::constant_accel:
      // w0 tau + alpha tau^2 / 2 = remaining, in the form without cancellation.
      return 2.0 * remaining /
             (p.omega_start + std::sqrt(p.omega_start * p.omega_start + 2.0 * p.alpha * remaining));
    case Kind::exponential: {
      // The angle is convex and increasing in tau, so Newton from any point above the root
      // approaches it monotonically: stop when a step no longer decreases tau. In u = tau/T
      // the root solves u = c - beta exp(-u) (c: where the asymptote reaches the angle, beta =
      // (w* - w0) / w*); u1 = c - beta exp(-c) is above the root and within (beta e^-u)^2 of it.
      const double c =
          (remaining / p.time_constant_s + (p.omega_target - p.omega_start)) / p.omega_target;
      const double beta = (p.omega_target - p.omega_start) / p.omega_target;
      double tau = p.time_constant_s * (c - beta * std::exp(-c));
      for (int i = 0; i < 100; ++i) {
        // One exp serves f and f': for u >= 1, u + expm1(-u) = (u + e) - 1 loses nothing.
        const double u = tau / p.time_constant_s;
        const double e = std::exp(-u);
        const double excess = u >= 1.0 ? (u + e) - 1.0 : excess_over_exponential(u);
        const double f = p.omega_start * tau +
                         (p.omega_target - p.omega_start) * p.time_constant_s * excess - remaining;
        if (!(f > 0.0)) break;
        const double slope = p.omega_target - (p.omega_target - p.omega_start) * e;
        const double next = tau - f / slope;
        if (!(next < tau)) break;
        tau = next;
      }
      return tau;
    }
    case Kind::hold:
      break;
  }
  return p.omega_start > 0.0 ? remaining / p.omega_start : kInf;
}

double ExactMotion::motor_speed_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return omega_after(p, t_s - p.t_start_s);
}

double ExactMotion::speed_at(double t_s) const noexcept { return k_sys_ * motor_speed_at(t_s); }

double ExactMotion::distance_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return k_sys_ * angle_after(p, t_s - p.t_start_s);
}

double ExactMotion::acceleration_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  const double tau = t_s - p.t_start_s;
  switch (p.kind) {
    case Kind::constant_accel:
      return k_sys_ * p.alpha;
    case Kind::exponential:
      return k_sys_ * (p.omega_target - omega_after(p, tau)) / p.time_constant_s;
    case Kind::hold:
      break;
  }
  return 0.0;
}

double ExactMotion::time_to_distance(double distance_m) const noexcept {
  if (!(distance_m > 0.0)) return 0.0;
  const double angle = distance_m / k_sys_;
  for (std::size_t i = 0; i < count_; ++i) {
    const Phase& p = phases_[i];
    const bool last = i + 1 == count_;
    if (last || angle <= phases_[i + 1].angle_start) {
      return p.t_start_s + time_to_angle(p, angle);
    }
  }
  return kInf;
}

double ExactMotion::flat_first_segment_time() const noexcept {
  return first_flat_ && count_ > 0 && phases_[0].kind == Kind::constant_accel
             ? phases_[0].duration_s
             : 0.0;
}

}  // namespace drivesweep
