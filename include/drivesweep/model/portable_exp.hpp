#pragma once
// exp(x) from +, -, * and bit operations only: no table, no branch, no library call. The exact
// motion (eqs. 57-59) calls it in the scalar path and, lane by lane, in the batch evaluator, which
// the compiler vectorises; the same operations in the same order give both the same bits.

#include <bit>
#include <cstdint>

namespace drivesweep {

// Within 1 ulp of e^x (tests compare it with the C library); 0 below about -745, +infinity above
// about 709.8, NaN for NaN.
[[nodiscard]] inline double portable_exp(double x) noexcept {
  constexpr double kLog2e = 0x1.71547652b82fep0;
  // ln 2 in two parts; the high part's last 20 bits are zero, so k * kLn2High is exact.
  constexpr double kLn2High = 0x1.62e42feep-1;
  constexpr double kLn2Low = 0x1.a39ef35793c76p-33;
  // Adding 1.5 * 2^52 rounds to the nearest integer and leaves it in the low bits.
  constexpr double kRoundShift = 0x1.8p52;
  // Outside +-1100 the result is 0 or infinity anyway; the clamp keeps k small. NaN passes.
  const double clamped_low = x < -1100.0 ? -1100.0 : x;
  const double clamped = clamped_low > 1100.0 ? 1100.0 : clamped_low;
  const double shifted = clamped * kLog2e + kRoundShift;
  const double k = shifted - kRoundShift;
  // e^x = 2^k e^r with |r| <= ln(2)/2.
  const double r = (clamped - k * kLn2High) - k * kLn2Low;
  // e^r - 1 - r by Horner's rule on the Taylor series to r^13 (the next term is below 5e-18).
  double tail = 1.0 / 6227020800.0;  // 1/13!
  tail = tail * r + 1.0 / 479001600.0;
  tail = tail * r + 1.0 / 39916800.0;
  tail = tail * r + 1.0 / 3628800.0;
  tail = tail * r + 1.0 / 362880.0;
  tail = tail * r + 1.0 / 40320.0;
  tail = tail * r + 1.0 / 5040.0;
  tail = tail * r + 1.0 / 720.0;
  tail = tail * r + 1.0 / 120.0;
  tail = tail * r + 1.0 / 24.0;
  tail = tail * r + 1.0 / 6.0;
  tail = tail * r + 0.5;
  const double e_r = 1.0 + (r + (r * r) * tail);
  // 2^k as two powers of two, each a normal number for |k| <= 1588, so that results in the
  // subnormal range are rounded once, by the last product.
  const auto k_int = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(shifted) -
                                               std::bit_cast<std::uint64_t>(kRoundShift));
  const std::int64_t k_half = k_int >> 1;
  const auto power_of_two = [](std::int64_t e) {
    return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
  };
  return e_r * power_of_two(k_half) * power_of_two(k_int - k_half);
}

}  // namespace drivesweep
