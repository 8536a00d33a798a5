#pragma once
// Eight doubles side by side (the GCC and Clang vector extension), for the batch evaluator, and
// the few operations the model's shared inline formulas need on them and on plain doubles alike:
// a choice by a mask, and a double's bits. Arithmetic and comparisons are the built-in operators;
// each lane rounds as a double does (IEEE 754), so a formula gives the same bits either way.

#include <bit>
#include <cstddef>
#include <cstdint>

namespace drivesweep {

inline constexpr std::size_t kLaneCount = 8;

typedef double LaneDoubles __attribute__((vector_size(8 * kLaneCount)));
// A comparison's result: all bits set in the lanes where it holds.
typedef std::int64_t LaneMask __attribute__((vector_size(8 * kLaneCount)));

// The mask type of a formula's number type: bool for double, LaneMask for LaneDoubles.
template <class Real>
struct MaskOf {
  using type = bool;
};
template <>
struct MaskOf<LaneDoubles> {
  using type = LaneMask;
};
template <class Real>
using Mask = typename MaskOf<Real>::type;

[[nodiscard, gnu::always_inline]] inline double select(bool condition, double if_true,
                                                       double if_false) noexcept {
  return condition ? if_true : if_false;
}
[[nodiscard, gnu::always_inline]] inline LaneDoubles select(LaneMask condition, LaneDoubles if_true,
                                                            LaneDoubles if_false) noexcept {
  return reinterpret_cast<LaneDoubles>((reinterpret_cast<LaneMask>(if_true) & condition) |
                                       (reinterpret_cast<LaneMask>(if_false) & ~condition));
}

// The bits of a double as an integer, and back (two's complement: differences wrap).
[[nodiscard, gnu::always_inline]] inline std::int64_t bits_of(double x) noexcept {
  return std::bit_cast<std::int64_t>(x);
}
[[nodiscard, gnu::always_inline]] inline LaneMask bits_of(LaneDoubles x) noexcept {
  return reinterpret_cast<LaneMask>(x);
}
[[nodiscard, gnu::always_inline]] inline double double_from_bits(std::int64_t bits) noexcept {
  return std::bit_cast<double>(bits);
}
[[nodiscard, gnu::always_inline]] inline LaneDoubles double_from_bits(LaneMask bits) noexcept {
  return reinterpret_cast<LaneDoubles>(bits);
}

// Transposes eight rows of eight lanes in place: afterwards rows[j][i] is what rows[i][j] was.
// Three rounds of shuffles, pairing lanes, then pairs, then quadruples.
[[gnu::always_inline]] inline void transpose(LaneDoubles (&rows)[kLaneCount]) noexcept {
  static_assert(kLaneCount == 8);
  LaneDoubles t[8], u[8];
  for (std::size_t i = 0; i < 8; i += 2) {
    t[i] = __builtin_shufflevector(rows[i], rows[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
    t[i + 1] = __builtin_shufflevector(rows[i], rows[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  for (std::size_t i = 0; i < 8; i += 4) {
    for (std::size_t k = 0; k < 2; ++k) {
      u[i + k] = __builtin_shufflevector(t[i + k], t[i + k + 2], 0, 1, 8, 9, 4, 5, 12, 13);
      u[i + k + 2] = __builtin_shufflevector(t[i + k], t[i + k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    rows[k] = __builtin_shufflevector(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    rows[k + 4] = __builtin_shufflevector(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

[[nodiscard, gnu::always_inline]] inline bool all_of(bool m) noexcept { return m; }
[[nodiscard, gnu::always_inline]] inline bool all_of(LaneMask m) noexcept {
  std::int64_t all = -1;
  for (std::size_t l = 0; l < kLaneCount; ++l) all &= m[l];
  return all != 0;
}
[[nodiscard, gnu::always_inline]] inline bool any_of(bool m) noexcept { return m; }
[[nodiscard, gnu::always_inline]] inline bool any_of(LaneMask m) noexcept {
  std::int64_t any = 0;
  for (std::size_t l = 0; l < kLaneCount; ++l) any |= m[l];
  return any != 0;
}

}  // namespace drivesweep
