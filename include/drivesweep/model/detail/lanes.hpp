#pragma once
// The operations the model's shared inline formulas use on a double and on the batch evaluator's
// lanes alike (native_lanes.hpp defines them for the lanes): a choice by a mask, the mask tests,
// and a double's bits. A formula written on a template parameter Real gives the same bits either
// way; Mask<Real> is what its comparisons give: bool for a double.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace drivesweep {

// The batch evaluator's lanes: eight designs side by side.
inline constexpr std::size_t kLaneCount = 8;

template <class Real>
using Mask = decltype(std::declval<Real>() < std::declval<Real>());

[[nodiscard, gnu::always_inline]] inline double select(bool condition, double if_true,
                                                       double if_false) noexcept {
  return condition ? if_true : if_false;
}

// The bits of a double as an integer, and back (two's complement: differences wrap).
[[nodiscard, gnu::always_inline]] inline std::int64_t bits_of(double x) noexcept {
  return std::bit_cast<std::int64_t>(x);
}
[[nodiscard, gnu::always_inline]] inline double double_from_bits(std::int64_t bits) noexcept {
  return std::bit_cast<double>(bits);
}

[[nodiscard, gnu::always_inline]] inline bool all_of(bool m) noexcept { return m; }
[[nodiscard, gnu::always_inline]] inline bool any_of(bool m) noexcept { return m; }

}  // namespace drivesweep
