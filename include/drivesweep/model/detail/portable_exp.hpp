#pragma once
// exp(x) and expm1(x) from +, -, * and bit operations only: no table, no branch, no library call.
// The exact motion (eqs. 57-59) and the sprint integrals call them in the scalar path and, lane
// by lane, in the batch evaluator, which the compiler vectorises; the same operations in the same
// order give both the same bits.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "drivesweep/model/detail/lanes.hpp"
#include "drivesweep/model/detail/polynomial.hpp"

namespace drivesweep {
namespace exp_detail {
// 2^e for a biased-exponent-sized e (normal range), from its bits.
[[nodiscard, gnu::always_inline]] inline double power_of_two(std::int64_t e) noexcept {
  return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
}
// The same on the lanes' integers (native_lanes.hpp).
template <class LaneIntegers>
[[nodiscard, gnu::always_inline]] inline auto power_of_two(LaneIntegers e) noexcept {
  return double_from_bits((e + 1023) << 52);
}

// x = k ln 2 + r with k an integer and |r| <= ln(2)/2; k as the bits of `shifted` less those of
// kRoundShift.
template <class Real>
struct Reduced {
  Real r;
  Real shifted;
};
// Adding 1.5 * 2^52 rounds to the nearest integer and leaves it in the low bits.
inline constexpr double kRoundShift = 0x1.8p52;

template <class Real>
[[nodiscard, gnu::always_inline]] inline Reduced<Real> reduce(Real x) noexcept {
  constexpr double kLog2e = 0x1.71547652b82fep0;
  // ln 2 in two parts; the high part's last 20 bits are zero, so k * kLn2High is exact.
  constexpr double kLn2High = 0x1.62e42feep-1;
  constexpr double kLn2Low = 0x1.a39ef35793c76p-33;
  // Outside +-1100 the result is 0 or infinity anyway; the clamp keeps k small. NaN passes.
  const Real clamped_low = select(x < -1100.0, Real{} - 1100.0, x);
  const Real clamped = select(clamped_low > 1100.0, Real{} + 1100.0, clamped_low);
  const Real shifted = clamped * kLog2e + kRoundShift;
  const Real k = shifted - kRoundShift;
  return {(clamped - k * kLn2High) - k * kLn2Low, shifted};
}

// e^r - 1 for |r| <= ln(2)/2: r + r^2 sum_i r^i / (i + 2)!, the Taylor series to r^13 (the next
// term is below 5e-18).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real expm1_of_reduced(Real r) noexcept {
  constexpr std::array<double, 12> kTail = [] {
    std::array<double, 12> c{};
    double factorial = 1.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      factorial *= static_cast<double>(i + 2);
      c[i] = 1.0 / factorial;
    }
    return c;
  }();
  const Real tail = polynomial(kTail, r);
  return r + (r * r) * tail;
}

// 2^k as two powers of two, each a normal number for |k| <= 1588, so that results in the
// subnormal range are rounded once, by the last product. shifted is near 1.5 * 2^52 (or NaN), so
// the difference of the bits cannot overflow.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real power_of_two_of(Real shifted, Real factor) noexcept {
  const auto k_int = bits_of(shifted) - bits_of(kRoundShift);
  const auto k_half = k_int >> 1;
  return factor * power_of_two(k_half) * power_of_two(k_int - k_half);
}
}  // namespace exp_detail

// Within 1 ulp of e^x (tests compare it with the C library); 0 below about -745, +infinity above
// about 709.8, NaN for NaN. Real is double or the lanes (native_lanes.hpp).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real portable_exp(Real x) noexcept {
  const exp_detail::Reduced<Real> reduced = exp_detail::reduce(x);
  const Real e_r = 1.0 + exp_detail::expm1_of_reduced(reduced.r);
  return exp_detail::power_of_two_of(reduced.shifted, e_r);
}

// e^x - 1 within 1 ulp of the C library's expm1 for x <= 0 (the sprint integrals' arguments;
// tests compare the two), within 2 ulp for 0 < x <= 709: with e^x = 2^k e^r,
// e^x - 1 = 2^k (e^r - 1) + (2^k - 1), each term exact but for e^r - 1's rounding; -1 below about
// -38, x itself at +-0, NaN for NaN. Real is double or the lanes (native_lanes.hpp).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real portable_expm1(Real x) noexcept {
  const exp_detail::Reduced<Real> reduced = exp_detail::reduce(x);
  const Real two_k = exp_detail::power_of_two_of(reduced.shifted, Real{} + 1.0);
  const Real result = exp_detail::expm1_of_reduced(reduced.r) * two_k + (two_k - 1.0);
  return select(x == 0.0, x, result);
}

}  // namespace drivesweep
