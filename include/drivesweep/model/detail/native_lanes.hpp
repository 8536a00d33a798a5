#pragma once
// Eight doubles side by side for the batch evaluator, as native registers of the instruction set
// the including translation unit is built for (lane_parts.hpp): kLaneCount / width parts, lane
// l in part l / width. Every operation the kernels and the model's shared formulas use is one
// here, applied part by part, so that no kernel indexes a lane and none is lowered lane by lane:
// arithmetic and comparisons with lanes or with a double, masks (&, |, ~), a choice by a mask,
// the smaller and larger of two, the square root, mask tests (any, all, the set lanes as bits),
// a double's bits as an integer and back, and an 8x8 transpose. Each lane rounds as a double does
// (IEEE 754), so a formula gives the same bits on lanes as on one double.
//
// Included only by the kernels' translation units, one per instruction set; the types live in an
// unnamed namespace, so that nothing built for one instruction set is shared with another unit.

#include <cstddef>
#include <cstdint>
#include <utility>

#include "drivesweep/model/detail/lane_parts.hpp"
#include "drivesweep/model/detail/lanes.hpp"

namespace drivesweep {
namespace {

inline constexpr std::size_t kLaneWidth = NativePart::kWidth;
inline constexpr std::size_t kLaneParts = kLaneCount / kLaneWidth;
static_assert(kLaneParts * kLaneWidth == kLaneCount, "the lanes fill whole native registers");

namespace lane_detail {
using Parts = std::make_index_sequence<kLaneParts>;

// Out whose part i is f(the arguments' parts i).
template <class Out, class F, class A, std::size_t... I>
[[nodiscard, gnu::always_inline]] inline Out map(F f, const A& a, std::index_sequence<I...>) {
  return Out{{f(a.part[I])...}};
}
template <class Out, class F, class A, class B, std::size_t... I>
[[nodiscard, gnu::always_inline]] inline Out map(F f, const A& a, const B& b,
                                                 std::index_sequence<I...>) {
  return Out{{f(a.part[I], b.part[I])...}};
}
template <class Out, class F, class A, class B, class C, std::size_t... I>
[[nodiscard, gnu::always_inline]] inline Out map(F f, const A& a, const B& b, const C& c,
                                                 std::index_sequence<I...>) {
  return Out{{f(a.part[I], b.part[I], c.part[I])...}};
}
}  // namespace lane_detail

// kLaneCount 64-bit integers: a comparison's mask (all bits set in the lanes where it holds) or
// the bits of doubles (two's complement: sums and differences wrap).
struct LaneMask {
  using Part = NativePart::Bits;
  Part part[kLaneParts];

  [[nodiscard, gnu::always_inline]] static LaneMask broadcast(std::int64_t x) noexcept {
    return lane_detail::map<LaneMask>(
        [x](Part) __attribute__((always_inline)) { return Part{} + x; }, LaneMask{},
        lane_detail::Parts{});
  }

#define DRIVESWEEP_LANE_MASK_OPERATOR(op)                                                          \
  [[nodiscard, gnu::always_inline]] friend LaneMask operator op(LaneMask a, LaneMask b) noexcept { \
    return lane_detail::map<LaneMask>(                                                             \
        [](Part x, Part y) __attribute__((always_inline)) { return x op y; }, a, b,                \
        lane_detail::Parts{});                                                                     \
  }                                                                                                \
  [[nodiscard, gnu::always_inline]] friend LaneMask operator op(LaneMask a,                        \
                                                                std::int64_t b) noexcept {         \
    return a op broadcast(b);                                                                      \
  }
  DRIVESWEEP_LANE_MASK_OPERATOR(&)
  DRIVESWEEP_LANE_MASK_OPERATOR(|)
  DRIVESWEEP_LANE_MASK_OPERATOR(+)
  DRIVESWEEP_LANE_MASK_OPERATOR(-)
#undef DRIVESWEEP_LANE_MASK_OPERATOR

  [[nodiscard, gnu::always_inline]] friend LaneMask operator~(LaneMask a) noexcept {
    return lane_detail::map<LaneMask>(
        [](Part x) __attribute__((always_inline)) { return ~x; }, a, lane_detail::Parts{});
  }
  [[gnu::always_inline]] friend LaneMask& operator&=(LaneMask& a, LaneMask b) noexcept {
    return a = a & b;
  }
  [[gnu::always_inline]] friend LaneMask& operator|=(LaneMask& a, LaneMask b) noexcept {
    return a = a | b;
  }
  // Shifts every lane's integer (arithmetically to the right: the sign stays).
  [[nodiscard, gnu::always_inline]] friend LaneMask operator<<(LaneMask a, int n) noexcept {
    return lane_detail::map<LaneMask>(
        [n](Part x) __attribute__((always_inline)) { return x << n; }, a, lane_detail::Parts{});
  }
  [[nodiscard, gnu::always_inline]] friend LaneMask operator>>(LaneMask a, int n) noexcept {
    return lane_detail::map<LaneMask>(
        [n](Part x) __attribute__((always_inline)) { return x >> n; }, a, lane_detail::Parts{});
  }

  // condition ? if_true : if_false, lane by lane (masks chosen by a mask).
  [[nodiscard, gnu::always_inline]] friend LaneMask select_mask(LaneMask condition,
                                                                LaneMask if_true,
                                                                LaneMask if_false) noexcept {
    return (if_true & condition) | (if_false & ~condition);
  }

  // Bit l set where lane l's mask is.
  [[nodiscard, gnu::always_inline]] friend unsigned set_lanes(LaneMask m) noexcept {
    unsigned bits = 0;
    [&]<std::size_t... I>(std::index_sequence<I...>) __attribute__((always_inline)) {
      ((bits |= NativePart::set_lanes(m.part[I]) << (I * kLaneWidth)), ...);
    }
    (lane_detail::Parts{});
    return bits;
  }
  [[nodiscard, gnu::always_inline]] friend bool any_of(LaneMask m) noexcept {
    return [&]<std::size_t... I>(std::index_sequence<I...>) __attribute__((always_inline)) {
      return NativePart::set_lanes((m.part[I] | ...)) != 0;
    }
    (lane_detail::Parts{});
  }
  [[nodiscard, gnu::always_inline]] friend bool all_of(LaneMask m) noexcept {
    return [&]<std::size_t... I>(std::index_sequence<I...>) __attribute__((always_inline)) {
      return NativePart::set_lanes((m.part[I] & ...)) == (1u << kLaneWidth) - 1;
    }
    (lane_detail::Parts{});
  }
};

// kLaneCount doubles.
struct LaneDoubles {
  using Part = NativePart::Doubles;
  Part part[kLaneParts];

  [[nodiscard, gnu::always_inline]] static LaneDoubles broadcast(double x) noexcept {
    return lane_detail::map<LaneDoubles>(
        [x](Part) __attribute__((always_inline)) { return Part{} + x; }, LaneDoubles{},
        lane_detail::Parts{});
  }

#define DRIVESWEEP_LANE_ARITHMETIC(op)                                                           \
  [[nodiscard, gnu::always_inline]] friend LaneDoubles operator op(LaneDoubles a,                \
                                                                   LaneDoubles b) noexcept {     \
    return lane_detail::map<LaneDoubles>(                                                        \
        [](Part x, Part y) __attribute__((always_inline)) { return x op y; }, a, b,              \
        lane_detail::Parts{});                                                                   \
  }                                                                                              \
  [[nodiscard, gnu::always_inline]] friend LaneDoubles operator op(LaneDoubles a,                \
                                                                   double b) noexcept {          \
    return lane_detail::map<LaneDoubles>(                                                        \
        [b](Part x) __attribute__((always_inline)) { return x op b; }, a, lane_detail::Parts{}); \
  }                                                                                              \
  [[nodiscard, gnu::always_inline]] friend LaneDoubles operator op(double a,                     \
                                                                   LaneDoubles b) noexcept {     \
    return lane_detail::map<LaneDoubles>(                                                        \
        [a](Part y) __attribute__((always_inline)) { return a op y; }, b, lane_detail::Parts{}); \
  }
  DRIVESWEEP_LANE_ARITHMETIC(+)
  DRIVESWEEP_LANE_ARITHMETIC(-)
  DRIVESWEEP_LANE_ARITHMETIC(*)
  DRIVESWEEP_LANE_ARITHMETIC(/)
#undef DRIVESWEEP_LANE_ARITHMETIC

#define DRIVESWEEP_LANE_COMPARISON(op, part_comparison, a_first)                                  \
  [[nodiscard, gnu::always_inline]] friend LaneMask operator op(LaneDoubles a,                    \
                                                                LaneDoubles b) noexcept {         \
    return lane_detail::map<LaneMask>(                                                            \
        [](Part x, Part y) __attribute__((always_inline)) {                                       \
          return a_first ? NativePart::part_comparison(x, y) : NativePart::part_comparison(y, x); \
        },                                                                                        \
        a, b, lane_detail::Parts{});                                                              \
  }                                                                                               \
  [[nodiscard, gnu::always_inline]] friend LaneMask operator op(LaneDoubles a,                    \
                                                                double b) noexcept {              \
    return a op broadcast(b);                                                                     \
  }                                                                                               \
  [[nodiscard, gnu::always_inline]] friend LaneMask operator op(double a,                         \
                                                                LaneDoubles b) noexcept {         \
    return broadcast(a) op b;                                                                     \
  }
  DRIVESWEEP_LANE_COMPARISON(<, less, true)
  DRIVESWEEP_LANE_COMPARISON(<=, less_equal, true)
  DRIVESWEEP_LANE_COMPARISON(>, less, false)
  DRIVESWEEP_LANE_COMPARISON(>=, less_equal, false)
  DRIVESWEEP_LANE_COMPARISON(==, equal, true)
  DRIVESWEEP_LANE_COMPARISON(!=, not_equal, true)
#undef DRIVESWEEP_LANE_COMPARISON

  [[nodiscard, gnu::always_inline]] friend LaneDoubles operator-(LaneDoubles a) noexcept {
    return lane_detail::map<LaneDoubles>(
        [](Part x) __attribute__((always_inline)) { return -x; }, a, lane_detail::Parts{});
  }

  // condition ? if_true : if_false, lane by lane.
  [[nodiscard, gnu::always_inline]] friend LaneDoubles select(LaneMask condition,
                                                              LaneDoubles if_true,
                                                              LaneDoubles if_false) noexcept {
    return lane_detail::map<LaneDoubles>(
        [](LaneMask::Part m, Part t, Part f)
            __attribute__((always_inline)) { return NativePart::select(m, t, f); },
        condition, if_true, if_false, lane_detail::Parts{});
  }
  // std::min(a, b) and std::max(a, b) lane by lane: b < a ? b : a, and a < b ? b : a.
  [[nodiscard, gnu::always_inline]] friend LaneDoubles min_of(LaneDoubles a,
                                                              LaneDoubles b) noexcept {
    return lane_detail::map<LaneDoubles>(
        [](Part x, Part y) __attribute__((always_inline)) { return NativePart::min(x, y); }, a, b,
        lane_detail::Parts{});
  }
  [[nodiscard, gnu::always_inline]] friend LaneDoubles max_of(LaneDoubles a,
                                                              LaneDoubles b) noexcept {
    return lane_detail::map<LaneDoubles>(
        [](Part x, Part y) __attribute__((always_inline)) { return NativePart::max(x, y); }, a, b,
        lane_detail::Parts{});
  }
  // The correctly rounded square root (IEEE 754), as std::sqrt's.
  [[nodiscard, gnu::always_inline]] friend LaneDoubles sqrt(LaneDoubles x) noexcept {
    return lane_detail::map<LaneDoubles>(
        [](Part y) __attribute__((always_inline)) { return NativePart::sqrt(y); }, x,
        lane_detail::Parts{});
  }

  // The lanes' bits as integers, and back.
  [[nodiscard, gnu::always_inline]] friend LaneMask bits_of(LaneDoubles x) noexcept {
    return lane_detail::map<LaneMask>(
        [](Part y) __attribute__((always_inline)) { return reinterpret_cast<LaneMask::Part>(y); },
        x, lane_detail::Parts{});
  }
};

[[nodiscard, gnu::always_inline]] inline LaneDoubles double_from_bits(LaneMask bits) noexcept {
  return lane_detail::map<LaneDoubles>(
      [](LaneMask::Part y)
          __attribute__((always_inline)) { return reinterpret_cast<LaneDoubles::Part>(y); },
      bits, lane_detail::Parts{});
}

static_assert(sizeof(LaneDoubles) == kLaneCount * sizeof(double) &&
                  sizeof(LaneMask) == kLaneCount * sizeof(std::int64_t),
              "the lanes are contiguous, lane l at offset l");

namespace lane_detail {
// Transposes the width x width block of parts r[k] in place: afterwards lane j of r[i] holds what
// lane i of r[j] held. log2(width) rounds of shuffles, pairing lanes, then pairs, then quadruples.
template <class Part, std::size_t Width>
[[gnu::always_inline]] inline void transpose_parts(Part (&r)[Width]) noexcept {
  if constexpr (Width == 2) {
    const Part a = __builtin_shufflevector(r[0], r[1], 0, 2);
    r[1] = __builtin_shufflevector(r[0], r[1], 1, 3);
    r[0] = a;
  } else if constexpr (Width == 4) {
    const Part t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6);
    const Part t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
    const Part t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6);
    const Part t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  } else {
    static_assert(Width == 8);
    Part t[8], u[8];
    for (std::size_t i = 0; i < 8; i += 2) {
      t[i] = __builtin_shufflevector(r[i], r[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
      t[i + 1] = __builtin_shufflevector(r[i], r[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
    }
    for (std::size_t i = 0; i < 8; i += 4) {
      for (std::size_t k = 0; k < 2; ++k) {
        u[i + k] = __builtin_shufflevector(t[i + k], t[i + k + 2], 0, 1, 8, 9, 4, 5, 12, 13);
        u[i + k + 2] = __builtin_shufflevector(t[i + k], t[i + k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
      }
    }
    for (std::size_t k = 0; k < 4; ++k) {
      r[k] = __builtin_shufflevector(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
      r[k + 4] = __builtin_shufflevector(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
    }
  }
}
}  // namespace lane_detail

// Transposes eight rows of eight lanes in place: afterwards lane j of rows[i] is what lane i of
// rows[j] was. Block (p, q) of parts, rows width q to width (q + 1) - 1 at part p, is transposed
// and moved to block (q, p).
[[gnu::always_inline]] inline void transpose(LaneDoubles (&rows)[kLaneCount]) noexcept {
  LaneDoubles out[kLaneCount];
  for (std::size_t p = 0; p < kLaneParts; ++p) {
    for (std::size_t q = 0; q < kLaneParts; ++q) {
      LaneDoubles::Part block[kLaneWidth];
      for (std::size_t k = 0; k < kLaneWidth; ++k) block[k] = rows[kLaneWidth * q + k].part[p];
      lane_detail::transpose_parts(block);
      for (std::size_t s = 0; s < kLaneWidth; ++s) out[kLaneWidth * p + s].part[q] = block[s];
    }
  }
  for (std::size_t i = 0; i < kLaneCount; ++i) rows[i] = out[i];
}

}  // namespace
}  // namespace drivesweep
