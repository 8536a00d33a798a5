#pragma once
// sum c[i] x^i by Estrin's scheme: neighbouring terms are paired, c[0] + c[1] x, c[2] + c[3] x,
// ..., then the pairs with x^2, those with x^4, and so on. Its chain of dependent operations is
// about 2 log2(N) long instead of Horner's 2N, which is what bounds the batch evaluator; its
// rounding error is as small for the series here, whose terms shrink.

#include <array>
#include <bit>
#include <cstddef>

namespace drivesweep {

namespace polynomial_detail {
// c[First] + ... + c[First + Count - 1] x^(Count - 1), where powers[k] = x^(2^k): the lower half
// (a power of two of the terms) plus x^half times the upper, each split again, all at compile
// time so that the result is straight-line code.
template <std::size_t First, std::size_t Count, class Real, std::size_t N, std::size_t P>
[[nodiscard, gnu::always_inline]] inline Real estrin(const std::array<double, N>& c,
                                                     const Real (&powers)[P]) noexcept {
  if constexpr (Count == 1) {
    return Real{} + c[First];
  } else {
    constexpr std::size_t kLog = std::bit_width(Count - 1) - 1;  // half = 2^kLog < Count
    constexpr std::size_t kHalf = std::size_t{1} << kLog;
    return estrin<First, kHalf>(c, powers) +
           estrin<First + kHalf, Count - kHalf>(c, powers) * powers[kLog];
  }
}
}  // namespace polynomial_detail

// Real is double or the lanes (native_lanes.hpp).
template <class Real, std::size_t N>
[[nodiscard, gnu::always_inline]] inline Real polynomial(const std::array<double, N>& c,
                                                         Real x) noexcept {
  static_assert(N > 0);
  constexpr std::size_t kPowers = N > 1 ? std::bit_width(N - 1) : 1;
  Real powers[kPowers];
  powers[0] = x;
  for (std::size_t k = 1; k < kPowers; ++k) powers[k] = powers[k - 1] * powers[k - 1];
  return polynomial_detail::estrin<0, N>(c, powers);
}

}  // namespace drivesweep
