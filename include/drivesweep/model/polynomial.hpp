#pragma once
// sum c[i] x^i by Estrin's scheme: neighbouring terms are paired, c[0] + c[1] x, c[2] + c[3] x,
// ..., then the pairs with x^2, those with x^4, and so on. Its chain of dependent operations is
// about 2 log2(N) long instead of Horner's 2N, which is what bounds the batch evaluator; its
// rounding error is as small for the series here, whose terms shrink.

#include <array>
#include <cstddef>

namespace drivesweep {

// Real is double or LaneDoubles (lanes.hpp).
template <class Real, std::size_t N>
[[nodiscard, gnu::always_inline]] inline Real polynomial(const std::array<double, N>& c,
                                                         Real x) noexcept {
  static_assert(N > 0);
  std::array<Real, N> level;
  std::size_t width = 0;
  for (std::size_t i = 0; i + 1 < N; i += 2) level[width++] = c[i] + c[i + 1] * x;
  if (N % 2 == 1) level[width++] = Real{} + c[N - 1];
  Real power = x;
  while (width > 1) {
    power = power * power;
    std::size_t next = 0;
    for (std::size_t i = 0; i + 1 < width; i += 2) level[next++] = level[i] + level[i + 1] * power;
    if (width % 2 == 1) level[next++] = level[width - 1];
    width = next;
  }
  return level[0];
}

}  // namespace drivesweep
