#include "drivesweep/model/battery_arc.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "drivesweep/model/detail/polynomial.hpp"

namespace drivesweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A function and its derivative at one point.
struct FunctionValue {
  double f, slope;
};

// Below this w the series are summed: the direct forms lose about 2 / w ulps to cancellation.
constexpr double kSeriesLimit = 0.125;

// -1/(k + j) for k = 0..19: the series of phi (j = 2) and psi (j = 3) below in powers of w; the
// next term is below 1e-18 of the sum for w < 1/8.
template <std::size_t j>
constexpr std::array<double, 20> kNegativeHarmonicTail = [] {
  std::array<double, 20> c{};
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = -1.0 / static_cast<double>(k + j);
  return c;
}();

// Finds u in [floor, from] where the falling function f (f(from) < 0) crosses 0, by Newton's
// method kept inside a bracket (bisection where a step would leave it). `f_and_slope(u)` gives f
// and f' at u from one evaluation of the arc there. `lo` is a first lower end: it is moved down
// until f(lo) >= 0, or to `floor`, which is returned when the crossing lies beyond it.
template <class F>
double solve_falling(F f_and_slope, double from, double floor, double lo) noexcept {
  double hi = from;
  double gap = std::max(from - lo, 0x1p-40 * std::max(1.0, std::fabs(from)));
  lo = std::max(from - gap, floor);
  FunctionValue at = f_and_slope(lo);
  while (at.f < 0.0) {
    if (lo == floor) return floor;
    gap *= 2.0;
    lo = std::max(floor, from - gap);
    at = f_and_slope(lo);
  }
  double u = lo;
  for (int i = 0; i < 200 && at.f != 0.0; ++i) {
    double next = u - at.f / at.slope;
    // A step below an ulp is convergence, tested before the bracket: at the root f is round-off,
    // and its step may land on the bracket's end (u itself), where bisection would then halve
    // the whole bracket down to an ulp.
    const bool converged = std::fabs(next - u) <= 0x1p-52 * std::max(1.0, std::fabs(u));
    if (!converged && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (converged || !(hi - lo > 0.0)) {
      u = next;
      break;
    }
    u = next;
    at = f_and_slope(u);
    if (at.f > 0.0) {
      lo = u;
    } else {
      hi = u;
    }
  }
  return u;
}

}  // namespace

// A point of the arc and the pieces of the antiderivatives there: w = C / (A s) in [0, 1),
// phi(w) = (ln(1 - w) + w) / w^2 and psi(w) = (ln(1 - w) + w + w^2/2) / w^3.
struct BatteryArc::Point {
  double u, s, phi, psi;
  double torque;  // e^u = A s - C
};

BatteryArc::BatteryArc(const PhysicalConstants& c) noexcept
    : q_(4.0 * c.motor_resistance_ohm * c.battery_limit_power_w),
      a_(c.torque_per_amp_nm / (2.0 * c.motor_resistance_ohm)),
      c_(c.torque_per_amp_nm * c.no_load_current_a + c.rolling_torque_nm),
      r_m_(c.motor_resistance_ohm),
      time_scale_(c.inertia_eq_kg_m2 / (2.0 * c.torque_constant_nm_per_a * a_)),
      angle_scale_(c.inertia_eq_kg_m2 /
                   (4.0 * c.torque_constant_nm_per_a * c.torque_constant_nm_per_a * a_)),
      heat_scale_(c.inertia_eq_kg_m2 /
                  (8.0 * c.motor_resistance_ohm * c.torque_constant_nm_per_a * a_)) {}

// s = q / (sqrt(E^2 + q) + E), the form of sqrt(E^2 + q) - E that does not cancel.
double BatteryArc::log_torque_at_emf(double emf_v) const noexcept {
  const double s = q_ / (std::sqrt(emf_v * emf_v + q_) + emf_v);
  const double torque = a_ * s - c_;
  return torque > 0.0 ? std::log(torque) : -kInf;
}

double BatteryArc::s_at(double u) const noexcept { return (c_ + std::exp(u)) / a_; }

double BatteryArc::emf_at(double u) const noexcept {
  const double s = s_at(u);
  return (q_ - s * s) / (2.0 * s);
}

double BatteryArc::current_at(double u) const noexcept { return s_at(u) / (2.0 * r_m_); }

BatteryArc::Point BatteryArc::point(double u) const noexcept {
  const double torque = std::exp(u);  // A s - C
  Point p{u, (c_ + torque) / a_, 0.0, 0.0, torque};
  const double w = c_ / (c_ + torque);
  if (w < kSeriesLimit) {
    p.phi = polynomial(kNegativeHarmonicTail<2>, w);
    p.psi = polynomial(kNegativeHarmonicTail<3>, w);
    return p;
  }
  // ln(1 - w) = ln(A s - C) - ln(A s): from u itself where 1 - w is small.
  const double log_rest = w <= 0.5 ? std::log1p(-w) : u - std::log(c_ + torque);
  p.phi = (log_rest + w) / (w * w);
  p.psi = (log_rest + w + 0.5 * w * w) / (w * w * w);
  return p;
}

BatteryArc::Anchor BatteryArc::anchor(double u_from) const noexcept {
  const Point a = point(u_from);
  return {u_from, a.phi / (a.s * a.s), a.psi / (a.s * a.s * a.s), a.torque};
}

// Antiderivatives (in s; constants dropped, ln(A s - C) = u):
//   int (q + s^2) / (s^2 (A s - C)) ds   = (q phi(w) / s^2 + u) / A
//   int (q^2 - s^4) / (s^3 (A s - C)) ds = (q^2 psi(w) / s^3 - s - (C / A) u) / A
//   int (q + s^2) / (A s - C) ds         = ((q + C^2 / A^2) u + s^2 / 2 + (C / A) s) / A
// and s_from - s_to = (e^u_from - e^u_to) / A. Each takes the later point b = point(u_to).
double BatteryArc::time_to_point(const Anchor& a, const Point& b) const noexcept {
  return time_scale_ * (q_ * (a.time_term - b.phi / (b.s * b.s)) + (a.u - b.u));
}

double BatteryArc::angle_to_point(const Anchor& a, const Point& b) const noexcept {
  const double ds = (a.torque - b.torque) / a_;
  return angle_scale_ *
         (q_ * q_ * (a.angle_term - b.psi / (b.s * b.s * b.s)) - ds - c_ / a_ * (a.u - b.u));
}

double BatteryArc::time_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return time_to_point(a, point(u_to));
}

double BatteryArc::angle_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return angle_to_point(a, point(u_to));
}

BatteryArc::Span BatteryArc::span_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return {kInf, kInf};
  const Point b = point(u_to);
  return {time_to_point(a, b), angle_to_point(a, b)};
}

double BatteryArc::heat_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  const double c_over_a = c_ / a_;
  const double torque_to = std::exp(u_to);
  const double s_from = (c_ + a.torque) / a_;  // s_at(u_from)
  const double s_to = (c_ + torque_to) / a_;   // s_at(u_to)
  const double ds = (a.torque - torque_to) / a_;
  return heat_scale_ *
         ((q_ + c_over_a * c_over_a) * (a.u - u_to) + 0.5 * ds * (s_from + s_to) + c_over_a * ds);
}

double BatteryArc::time_between(double u_from, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return time_from(anchor(u_from), u_to);
}

double BatteryArc::angle_between(double u_from, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return angle_from(anchor(u_from), u_to);
}

double BatteryArc::heat_between(double u_from, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return heat_from(anchor(u_from), u_to);
}

// d(time)/du = -time_scale (1 + q / s^2), whose size grows as u falls: the time is convex in -u,
// and the tangent at u_from gives the first lower end (as for the angle below).
double BatteryArc::point_after_time(const Anchor& from, double tau_s,
                                    double u_floor) const noexcept {
  if (!(tau_s > 0.0)) return from.u;
  const auto slope_at = [&](double s) { return -time_scale_ * (1.0 + q_ / (s * s)); };
  const auto f = [&](double u) {
    const Point b = point(u);
    return FunctionValue{time_to_point(from, b) - tau_s, slope_at(b.s)};
  };
  const double tangent_step = tau_s / -slope_at((c_ + from.torque) / a_);
  return solve_falling(f, from.u, u_floor, from.u - (tangent_step < kInf ? tangent_step : 1.0));
}

// d(angle)/du = -angle_scale (q^2 - s^4) / s^3, 0 at rest (s^2 = q). Its size grows as u
// falls (s falls), so the angle is convex in -u and every tangent lies below it: the tangent at
// u_from, and at u_floor (where the angle is floor_angle_rad, when that is finite), each reach
// angle_rad no later than the arc does. The nearer is the first lower end, and Newton's steps
// from there approach the root from one side.
double BatteryArc::point_after_angle(const Anchor& from, double angle_rad, double u_floor,
                                     double floor_angle_rad) const noexcept {
  if (!(angle_rad > 0.0)) return from.u;
  const auto slope_at = [&](double s) {
    return -angle_scale_ * (q_ * q_ - s * s * s * s) / (s * s * s);
  };
  const auto f = [&](double u) {
    const Point b = point(u);
    return FunctionValue{angle_to_point(from, b) - angle_rad, slope_at(b.s)};
  };
  const double tangent_step = angle_rad / -slope_at((c_ + from.torque) / a_);
  double lo = from.u - (tangent_step < kInf ? tangent_step : 1.0);
  if (floor_angle_rad < kInf && angle_rad < floor_angle_rad) {
    const double end_step = (floor_angle_rad - angle_rad) / -slope_at(s_at(u_floor));
    if (end_step < kInf) lo = std::max(lo, u_floor + end_step);
  }
  return solve_falling(f, from.u, u_floor, lo);
}

double BatteryArc::point_after_time(double u_from, double tau_s, double u_floor) const noexcept {
  if (!(tau_s > 0.0)) return u_from;
  return point_after_time(anchor(u_from), tau_s, u_floor);
}

double BatteryArc::point_after_angle(double u_from, double angle_rad,
                                     double u_floor) const noexcept {
  if (!(angle_rad > 0.0)) return u_from;
  return point_after_angle(anchor(u_from), angle_rad, u_floor, kInf);
}

}  // namespace drivesweep
