#pragma once
// The time at which an exponential phase of the motion (spec eqs. 58-59) has turned a given
// angle, in u = tau / T. ExactMotion runs it design by design and the batch evaluator lane by
// lane: inline and branch-free, so that both compute the same bits.
//
// In u the angle reached is T w* [(1 - beta) u + beta (u + expm1(-u))], beta = (w* - w0) / w*,
// so the root solves u = c - beta exp(-u), with c = a + beta and a = remaining / (T w*):
// u = c + W_0(z), z = -beta exp(-c). Near z = 0 (u above about 3) the series of W_0 gives u at
// once. Otherwise Newton's method runs from that partial sum, which lies above the root; the
// function is convex and increasing, so the iterates fall monotonically, each error about
// (F''/2F') times the square of the last step: it stops once that is below an ulp.

#include <array>
#include <cstddef>

#include "drivesweep/model/detail/lanes.hpp"
#include "drivesweep/model/detail/polynomial.hpp"
#include "drivesweep/model/detail/portable_exp.hpp"

namespace drivesweep::time_solve {

// 1/(k+2)! for k = 0..19: the coefficients of (u + expm1(-u)) / u^2 in powers of -u.
inline constexpr std::array<double, 20> kExcessSeries = [] {
  std::array<double, 20> c{};
  double inverse_factorial = 0.5;
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k] = inverse_factorial;
    inverse_factorial /= static_cast<double>(k + 3);
  }
  return c;
}();

// u + expm1(-u) = u^2/2! - u^3/3! + ... for u < 1, where the direct form cancels: 20 terms (the
// next is below 1e-16 of the sum). Real is double or
// the lanes (native_lanes.hpp), here and below.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real excess_series(Real u) noexcept {
  return polynomial(kExcessSeries, -u) * u * u;
}

// Where the Lambert W series below is summed instead of solved by Newton's method.
inline constexpr double kLambertSeriesLimit = 0.05;

// W_0(z) = sum_n (-n)^(n-1) / n! z^n for -0.05 <= z <= 0: its terms shrink by e|z| <= 0.14,
// so 17 of them leave an error below 1e-17.
inline constexpr std::array<double, 17> kLambertSeries = [] {
  std::array<double, 17> c{};
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    double term = 1.0;  // (-n)^(n-1) / n!, built factor by factor: -n/k for k = 1..n-1, then 1/n
    for (std::size_t k = 1; k < i + 1; ++k) term *= -n / static_cast<double>(k);
    c[i] = term / n;
  }
  return c;
}();

template <class Real>
[[nodiscard, gnu::always_inline]] inline Real lambert_w0_near_zero(Real z) noexcept {
  return polynomial(kLambertSeries, z) * z;
}

template <class Real>
struct Start {
  Real u;                  // the partial sum of the series: the root, or Newton's starting point
  Mask<Real> is_the_root;  // the series alone has converged
};

// From beta = (w* - w0) / w* and a = remaining / (T w*).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Start<Real> start(Real beta, Real a) noexcept {
  const Real c = a + beta;
  const Real z = -beta * portable_exp(-c);
  // Every term of the series is negative, so a partial sum starts Newton above the root.
  return {c + lambert_w0_near_zero(z), z >= -kLambertSeriesLimit};
}

template <class Real>
struct Step {
  Real u;                // the next iterate
  Mask<Real> moved;      // false: the iterate did not fall, u is the root to round-off
  Mask<Real> converged;  // the next step would change u by less than an ulp
};

// One Newton step on F(u) = (1 - beta) u + beta (u + expm1(-u)) - a.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Step<Real> newton_step(Real u, Real beta,
                                                                Real a) noexcept {
  // One exp serves F and F': for u >= 1, u + expm1(-u) = (u + e) - 1 loses nothing. The series
  // is summed only where some u is below 1 (a select keeps each lane's own choice).
  const Real e = portable_exp(-u);
  const Mask<Real> direct = u >= 1.0;
  const Real excess =
      all_of(direct) ? (u + e) - 1.0 : select(direct, (u + e) - 1.0, excess_series(u));
  const Real f = (1.0 - beta) * u + beta * excess - a;
  const Real slope = 1.0 - beta * e;
  const Real step = f / slope;
  const Real next = u - step;
  const Mask<Real> moved = (f > 0.0) & (next < u);
  return {select(moved, next, u), moved, beta * e / (2.0 * slope) * step * step <= 0x1p-56 * next};
}

// The most Newton steps taken; in practice four or five.
inline constexpr int kMaxNewtonSteps = 100;

}  // namespace drivesweep::time_solve
