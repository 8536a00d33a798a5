#include "drivesweep/model/exact_motion.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace drivesweep {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A few ulps: how close to its asymptote a segment's end may be and still count as the asymptote.
constexpr double kRoundOff = 0x1p-50;

// 1/(k+2)! for k = 0..19: the coefficients of (u + expm1(-u)) / u^2 in powers of -u.
constexpr std::array<double, 20> kExcessSeries = [] {
  std::array<double, 20> c{};
  double inverse_factorial = 0.5;
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k] = inverse_factorial;
    inverse_factorial /= static_cast<double>(k + 3);
  }
  return c;
}();

// u + expm1(-u) = u^2/2! - u^3/3! + ...: both forms are exact in exact arithmetic, but the
// direct one cancels for small u, so below 1 the series is summed (20 terms: the next is below
// 1e-16 of the sum), by Horner's rule on fixed coefficients.
double excess_over_exponential(double u) noexcept {
  if (u >= 1.0) return u + std::expm1(-u);
  double sum = 0.0;
  for (std::size_t k = kExcessSeries.size(); k-- > 0;) sum = sum * -u + kExcessSeries[k];
  return sum * u * u;
}

// Where the Lambert W series below is summed instead of solved by Newton's method.
constexpr double kLambertSeriesLimit = 0.05;

// W_0(z) = sum_n (-n)^(n-1) / n! z^n for -0.05 <= z <= 0: its terms shrink by e|z| <= 0.14,
// so 17 of them leave an error below 1e-17.
constexpr std::array<double, 17> kLambertSeries = [] {
  std::array<double, 17> c{};
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    double term = 1.0;  // (-n)^(n-1) / n!, built factor by factor: -n/k for k = 1..n-1, then 1/n
    for (std::size_t k = 1; k < i + 1; ++k) term *= -n / static_cast<double>(k);
    c[i] = term / n;
  }
  return c;
}();

double lambert_w0_near_zero(double z) noexcept {
  double sum = 0.0;
  for (std::size_t i = kLambertSeries.size(); i-- > 0;) sum = sum * z + kLambertSeries[i];
  return sum * z;
}
}  // namespace

// Angle turned tau into an exponential phase: the integral of w* - (w* - w0) exp(-tau/T),
// written as w0 tau + (w* - w0) T (u + expm1(-u)) with u = tau/T so that no terms cancel.
double ExactMotion::exponential_angle(const Phase& p, double tau) noexcept {
  return p.omega_start * tau + (p.omega_target - p.omega_start) * p.time_constant_s *
                                   excess_over_exponential(tau / p.time_constant_s);
}

ExactMotion::Phase& ExactMotion::start_phase(Kind kind, double t_s, double omega,
                                             double angle) noexcept {
  Phase& p = phases_[count_++];
  p.kind = kind;
  p.t_start_s = t_s;
  p.omega_start = omega;
  p.angle_start = angle;
  p.duration_s = kInf;
  return p;
}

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
    Phase* p = nullptr;
    if (s.slope_nm_s_per_rad == 0.0) {
      // Constant torque: constant acceleration alpha = tau / I_eq (eq. 57).
      p = &start_phase(Kind::constant_accel, t, omega, angle);
      p->alpha = s.torque_at_zero_nm / inertia_;
      p->duration_s = (s.omega_end_rad_s - omega) / p->alpha;
    } else {
      // I dw/dt = a + b w: w(tau) = w* - (w* - w0) exp(-tau / T), w* = -a/b, T = I / |b|.
      p = &start_phase(Kind::exponential, t, omega, angle);
      p->omega_target = -s.torque_at_zero_nm / s.slope_nm_s_per_rad;
      p->time_constant_s = -inertia_ / s.slope_nm_s_per_rad;
      // An end within round-off of w* (the motor line's own zero, omega_NL) is never reached.
      if (p->omega_target - s.omega_end_rad_s > kRoundOff * p->omega_target) {
        p->duration_s = p->time_constant_s *
                        std::log((p->omega_target - omega) / (p->omega_target - s.omega_end_rad_s));
      }
    }
    if (p->duration_s == kInf) return;
    t += p->duration_s;
    omega = s.omega_end_rad_s;
    angle = angle_after(*p, p->duration_s);
  }
  start_phase(Kind::hold, t, omega, angle);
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

// In u = tau/T the angle reached is T w* [(1 - beta) u + beta (u + expm1(-u))], beta =
// (w* - w0) / w*, so the root solves u = c - beta exp(-u), with c = a + beta and a =
// remaining / (T w*): u = c + W_0(z), z = -beta exp(-c). Near z = 0 (u above about 3) the series
// of W_0 gives u at once. Otherwise Newton's method runs from that partial sum, which lies above
// the root; the function is convex and increasing, so the iterates fall monotonically, each error
// about (F''/2F') times the square of the last step: stop once that is below an ulp.
double ExactMotion::exponential_time_to_angle(const Phase& p, double remaining) noexcept {
  const double beta = (p.omega_target - p.omega_start) / p.omega_target;
  const double a = remaining / (p.time_constant_s * p.omega_target);
  const double c = a + beta;
  const double z = -beta * std::exp(-c);
  // Every term of the series is negative, so a partial sum starts Newton above the root.
  double u = c + lambert_w0_near_zero(z);
  if (z >= -kLambertSeriesLimit) return u;
  for (int i = 0; i < 100; ++i) {
    // One exp serves F and F': for u >= 1, u + expm1(-u) = (u + e) - 1 loses nothing.
    const double e = std::exp(-u);
    const double excess = u >= 1.0 ? (u + e) - 1.0 : excess_over_exponential(u);
    const double f = (1.0 - beta) * u + beta * excess - a;
    if (!(f > 0.0)) break;
    const double slope = 1.0 - beta * e;
    const double step = f / slope;
    const double next = u - step;
    if (!(next < u)) break;
    u = next;
    if (beta * e / (2.0 * slope) * step * step <= 0x1p-56 * u) break;
  }
  return u;
}

double ExactMotion::time_to_angle(const Phase& p, double angle) noexcept {
  const double remaining = angle - p.angle_start;
  switch (p.kind) {
    case Kind::constant_accel:
      // w0 tau + alpha tau^2 / 2 = remaining, in the form without cancellation.
      return 2.0 * remaining /
             (p.omega_start + std::sqrt(p.omega_start * p.omega_start + 2.0 * p.alpha * remaining));
    case Kind::exponential:
      return p.time_constant_s * exponential_time_to_angle(p, remaining);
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
