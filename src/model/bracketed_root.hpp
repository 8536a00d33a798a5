#pragma once
// The root of a function between two points where its signs differ, to the last bit.

#include <cmath>

namespace drivesweep::match_detail {

// The root of f in [lo, hi], where f(lo) = f_lo and f(hi) = f_hi have opposite signs, by the
// Illinois variant of false position (bisection where a step would leave the bracket).
template <class F>
[[nodiscard]] double bracketed_root(F f, double lo, double hi, double f_lo, double f_hi) noexcept {
  constexpr int kMaxSteps = 200;
  int side = 0;
  for (int i = 0; i < kMaxSteps; ++i) {
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    if (!(x > lo && x < hi)) break;  // lo and hi are neighbouring doubles
    const double fx = f(x);
    if (fx == 0.0) return x;
    if ((fx > 0.0) == (f_lo > 0.0)) {
      lo = x;
      f_lo = fx;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = x;
      f_hi = fx;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  return std::fabs(f_lo) < std::fabs(f_hi) ? lo : hi;
}

}  // namespace drivesweep::match_detail
