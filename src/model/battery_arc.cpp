#include "drivesweep/model/battery_arc.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "drivesweep/model/detail/polynomial.hpp"

namespace drivesweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A function and its first and second derivatives at one point.
struct FunctionValue {
  double f, slope, second;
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

// Finds u in [floor, from] where the falling function f (f(from) < 0) crosses 0, by Halley's
// method kept inside a bracket (bisection where a step would leave it). `f_and_slope(u)` gives f,
// f' and f'' at u from one evaluation of the arc there. `lo` is a first lower end: it is moved down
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
    // Halley's step, 2 f f' / (2 f'^2 - f f''): Newton's over 1 - f f'' / (2 f'^2), which leaves
    // an error of the third order; where that factor is far from 1 (far from the root, where the
    // bracket keeps the steps safe), Newton's own.
    const double slope2 = at.slope * at.slope;
    const double denominator = 2.0 * slope2 - at.f * at.second;
    double next = denominator > slope2 && denominator < 4.0 * slope2
                      ? u - 2.0 * at.f * at.slope / denominator
                      : u - at.f / at.slope;
    // A step below an ulp is convergence, tested before the bracket: at the root f is round-off,
    // and its step may land on the bracket's end (u itself), where bisection would then halve
    // the whole bracket down to an ulp.
    const double step = std::fabs(next - u);
    const double scale = std::max(1.0, std::fabs(u));
    const double ulp = 0x1p-52 * scale;
    const bool converged = step <= ulp;
    const bool inside = next > lo && next < hi;
    if (!converged && !inside) next = 0.5 * (lo + hi);
    // Newton's error after a short step d is (f'' / 2 f') d^2, f'' taken between u and the root
    // (where it is f''(u) to a few parts in 2^20), and Halley's step ends within that of
    // Newton's: when it is below a quarter ulp, next is the root to round-off, and evaluating
    // there would only confirm it.
    const bool last = inside && step <= 0x1p-20 * scale &&
                      step * step * std::fabs(at.second) <= 0.5 * ulp * std::fabs(at.slope);
    if (converged || last || !(hi - lo > 0.0)) {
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
// phi(w) = (ln(1 - w) + w) / w^2 and psi(w) = (ln(1 - w) + w + w^2/2) / w^3, and the terms
// phi / s^2 and psi / s^3. Since w s = C / A, those are (ln(1 - w) + w) (A / C)^2 and
// (ln(1 - w) + w + w^2/2) (A / C)^3 where the direct forms are used.
struct BatteryArc::Point {
  double u, s, inverse_s, time_term, angle_term;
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
                  (8.0 * c.motor_resistance_ohm * c.torque_constant_nm_per_a * a_)),
      inverse_a_(1.0 / a_),
      a_over_c_(c_ > 0.0 ? a_ / c_ : 0.0) {}

// s = q / (sqrt(E^2 + q) + E), the form of sqrt(E^2 + q) - E that does not cancel.
double BatteryArc::torque_at_emf(double emf_v) const noexcept {
  const double s = q_ / (std::sqrt(emf_v * emf_v + q_) + emf_v);
  return a_ * s - c_;
}

double BatteryArc::log_torque_at_emf(double emf_v) const noexcept {
  const double torque = torque_at_emf(emf_v);
  return torque > 0.0 ? std::log(torque) : -kInf;
}

double BatteryArc::s_at(double u) const noexcept { return s_at_torque(std::exp(u)); }

double BatteryArc::emf_at(double u) const noexcept {
  const double s = s_at(u);
  return (q_ - s * s) / (2.0 * s);
}

double BatteryArc::current_at(double u) const noexcept { return s_at(u) / (2.0 * r_m_); }

BatteryArc::Point BatteryArc::point(double u) const noexcept { return point(u, std::exp(u)); }

BatteryArc::Point BatteryArc::point(double u, double torque) const noexcept {
  const double sum = c_ + torque;  // A s
  const double inverse_sum = 1.0 / sum;
  const double w = c_ * inverse_sum;
  Point p{u, sum * inverse_a_, a_ * inverse_sum, 0.0, 0.0, torque};
  if (w < kSeriesLimit) {
    const double inverse_s2 = p.inverse_s * p.inverse_s;
    p.time_term = polynomial(kNegativeHarmonicTail<2>, w) * inverse_s2;
    p.angle_term = polynomial(kNegativeHarmonicTail<3>, w) * inverse_s2 * p.inverse_s;
    return p;
  }
  // ln(1 - w) = ln(A s - C) - ln(A s): from u itself where 1 - w is small.
  const double log_rest = w <= 0.5 ? std::log1p(-w) : u - std::log(sum);
  const double a_over_c2 = a_over_c_ * a_over_c_;
  p.time_term = (log_rest + w) * a_over_c2;
  p.angle_term = (log_rest + w + 0.5 * w * w) * a_over_c2 * a_over_c_;
  return p;
}

BatteryArc::Anchor BatteryArc::anchor(double u_from) const noexcept {
  return anchor(u_from, std::exp(u_from));
}

BatteryArc::Anchor BatteryArc::anchor(double u_from, double torque_from) const noexcept {
  const Point a = point(u_from, torque_from);
  return {u_from, a.time_term, a.angle_term, a.torque};
}

// Antiderivatives (in s; constants dropped, ln(A s - C) = u):
//   int (q + s^2) / (s^2 (A s - C)) ds   = (q phi(w) / s^2 + u) / A
//   int (q^2 - s^4) / (s^3 (A s - C)) ds = (q^2 psi(w) / s^3 - s - (C / A) u) / A
//   int (q + s^2) / (A s - C) ds         = ((q + C^2 / A^2) u + s^2 / 2 + (C / A) s) / A
// and s_from - s_to = (e^u_from - e^u_to) / A. Each takes the later point b = point(u_to).
double BatteryArc::time_to_point(const Anchor& a, const Point& b) const noexcept {
  return time_scale_ * (q_ * (a.time_term - b.time_term) + (a.u - b.u));
}

double BatteryArc::angle_to_point(const Anchor& a, const Point& b) const noexcept {
  const double ds = (a.torque - b.torque) * inverse_a_;
  return angle_scale_ *
         (q_ * q_ * (a.angle_term - b.angle_term) - ds - c_ * inverse_a_ * (a.u - b.u));
}

double BatteryArc::time_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return time_to_point(a, point(u_to));
}

double BatteryArc::time_from(const Anchor& a, double u_to, double torque_to) const noexcept {
  return time_to_point(a, point(u_to, torque_to));
}

double BatteryArc::angle_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return angle_to_point(a, point(u_to));
}

BatteryArc::Span BatteryArc::span_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return {kInf, kInf};
  return span_from(a, u_to, std::exp(u_to));
}

BatteryArc::Span BatteryArc::span_from(const Anchor& a, double u_to,
                                       double torque_to) const noexcept {
  const Point b = point(u_to, torque_to);
  return {time_to_point(a, b), angle_to_point(a, b)};
}

double BatteryArc::heat_from(const Anchor& a, double u_to) const noexcept {
  if (u_to == -kInf) return kInf;
  return heat_from(a, u_to, std::exp(u_to));
}

double BatteryArc::heat_from(const Anchor& a, double u_to, double torque_to) const noexcept {
  const double c_over_a = c_ * inverse_a_;
  const double s_from = (c_ + a.torque) * inverse_a_;  // s_at(u_from)
  const double s_to = (c_ + torque_to) * inverse_a_;   // s_at(u_to)
  const double ds = (a.torque - torque_to) * inverse_a_;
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
  return heat_from(Anchor{u_from, 0.0, 0.0, std::exp(u_from)}, u_to);  // only u and e^u
}

// d(time)/du = -time_scale (1 + q / s^2) and d(angle)/du = -angle_scale (q^2 - s^4) / s^3 (0 at
// rest, s^2 = q); with ds/du = e^u / A, d^2(time)/du^2 = 2 time_scale q e^u / (A s^3) and
// d^2(angle)/du^2 = angle_scale (3 q^2 / s^4 + 1) e^u / A.
BatteryArc::Slopes BatteryArc::time_slopes(const Point& b) const noexcept {
  const double inverse_s2 = b.inverse_s * b.inverse_s;
  return {-time_scale_ * (1.0 + q_ * inverse_s2),
          2.0 * time_scale_ * q_ * b.torque * inverse_a_ * inverse_s2 * b.inverse_s};
}

BatteryArc::Slopes BatteryArc::angle_slopes(const Point& b) const noexcept {
  const double q2 = q_ * q_;
  const double inverse_s3 = b.inverse_s * b.inverse_s * b.inverse_s;
  return {-angle_scale_ * (q2 * inverse_s3 - b.s),
          angle_scale_ * (3.0 * q2 * inverse_s3 * b.inverse_s + 1.0) * b.torque * inverse_a_};
}

// The size of d(time)/du grows as u falls: the time is convex in -u, and the tangent at u_from
// gives the first lower end (as for the angle below).
double BatteryArc::point_after_time(const Anchor& from, double tau_s,
                                    double u_floor) const noexcept {
  if (!(tau_s > 0.0)) return from.u;
  const auto f = [&](double u) {
    const Point b = point(u);
    const Slopes d = time_slopes(b);
    return FunctionValue{time_to_point(from, b) - tau_s, d.first, d.second};
  };
  const double s_from = (c_ + from.torque) / a_;
  const double tangent_step = tau_s / (time_scale_ * (1.0 + q_ / (s_from * s_from)));
  return solve_falling(f, from.u, u_floor, from.u - (tangent_step < kInf ? tangent_step : 1.0));
}

// The size of d(angle)/du grows as u falls (s falls), so the angle is convex in -u and every
// tangent lies below it: the tangent at u_from, and at u_floor (where the angle is
// floor_angle_rad, when that is finite), each reach angle_rad no later than the arc does. The
// nearer is the first lower end, and Newton's steps from there approach the root from one side.
double BatteryArc::solve_angle(const Anchor& from, double angle_rad, double u_floor,
                               double floor_angle_rad, double floor_torque,
                               Point& last) const noexcept {
  const auto slope_at = [&](double s) {
    return -angle_scale_ * (q_ * q_ - s * s * s * s) / (s * s * s);
  };
  const auto f = [&](double u) {
    last = point(u);
    const Slopes d = angle_slopes(last);
    return FunctionValue{angle_to_point(from, last) - angle_rad, d.first, d.second};
  };
  const double tangent_step = angle_rad / -slope_at((c_ + from.torque) / a_);
  double lo = from.u - (tangent_step < kInf ? tangent_step : 1.0);
  if (floor_angle_rad < kInf && angle_rad < floor_angle_rad) {
    const double end_step = (floor_angle_rad - angle_rad) / -slope_at((c_ + floor_torque) / a_);
    if (end_step < kInf) lo = std::max(lo, u_floor + end_step);
  }
  return solve_falling(f, from.u, u_floor, lo);
}

double BatteryArc::point_after_angle(const Anchor& from, double angle_rad, double u_floor,
                                     double floor_angle_rad, double floor_torque) const noexcept {
  if (!(angle_rad > 0.0)) return from.u;
  Point last{};
  return solve_angle(from, angle_rad, u_floor, floor_angle_rad, floor_torque, last);
}

// The solve ends a Newton step past the last point it evaluated, b: the time there is b's plus
// the step's Taylor terms to the second order (the third is below round-off for a step under
// 2^-20); a longer step (a bisection, or the floor) takes the closed form at u itself.
BatteryArc::Reached BatteryArc::reach_angle(const Anchor& from, double angle_rad, double u_floor,
                                            double floor_angle_rad,
                                            double floor_torque) const noexcept {
  if (!(angle_rad > 0.0)) return {from.u, 0.0};
  Point b{};
  b.u = std::numeric_limits<double>::quiet_NaN();
  const double u = solve_angle(from, angle_rad, u_floor, floor_angle_rad, floor_torque, b);
  const double d = u - b.u;
  if (!(std::fabs(d) <= 0x1p-20 * std::max(1.0, std::fabs(u)))) return {u, time_from(from, u)};
  const Slopes t = time_slopes(b);
  return {u, time_to_point(from, b) + d * (t.first + 0.5 * t.second * d)};
}

double BatteryArc::point_after_time(double u_from, double tau_s, double u_floor) const noexcept {
  if (!(tau_s > 0.0)) return u_from;
  return point_after_time(anchor(u_from), tau_s, u_floor);
}

double BatteryArc::point_after_angle(double u_from, double angle_rad,
                                     double u_floor) const noexcept {
  if (!(angle_rad > 0.0)) return u_from;
  return point_after_angle(anchor(u_from), angle_rad, u_floor, kInf, 0.0);
}

}  // namespace drivesweep
