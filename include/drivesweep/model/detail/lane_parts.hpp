#pragma once
// One native register of doubles for the instruction set the including translation unit is built
// for, and the few operations on it that the vector extension does not spell as an operator: the
// square root, a choice by a mask, the smaller and the larger of two, and which lanes of a mask
// are set. Arithmetic, comparisons and bit operations are the built-in operators (GCC and Clang
// vector extension). A mask is what a comparison gives: all bits set in the lanes where it holds,
// none elsewhere; every operation here is exact, so it gives the bits a double's would.
//
// AVX-512: one 512-bit register holds the eight lanes; AVX2: 256 bits, two; SSE2 (the x86-64
// baseline) and NEON (aarch64): 128 bits, four. Elsewhere a 128-bit vector the compiler lowers as
// it can.

#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <immintrin.h>
#elif defined(__ARM_NEON) && defined(__aarch64__)
#include <arm_neon.h>
#endif

namespace drivesweep {
namespace {  // built for one instruction set per translation unit: never shared between units

// What the parts below share, for vector types whose built-in operators work lane by lane (each
// a template on the argument's type, deduced at the call). The comparisons as the operators
// compare (a NaN compares unequal, and false otherwise):
struct OperatorComparisons {
  template <class D>
  [[nodiscard, gnu::always_inline]] static auto less(D a, D b) noexcept {
    return a < b;
  }
  template <class D>
  [[nodiscard, gnu::always_inline]] static auto less_equal(D a, D b) noexcept {
    return a <= b;
  }
  template <class D>
  [[nodiscard, gnu::always_inline]] static auto equal(D a, D b) noexcept {
    return a == b;
  }
  template <class D>
  [[nodiscard, gnu::always_inline]] static auto not_equal(D a, D b) noexcept {
    return a != b;
  }
};
// A choice by a mask in bit operations: t's bits where m is set, f's elsewhere.
struct BitwiseSelect {
  template <class D, class Bits>
  [[nodiscard, gnu::always_inline]] static D select(Bits m, D t, D f) noexcept {
    return reinterpret_cast<D>((reinterpret_cast<Bits>(t) & m) | (reinterpret_cast<Bits>(f) & ~m));
  }
};

#if defined(__AVX512F__) && defined(__AVX512DQ__)

struct NativePart : OperatorComparisons, BitwiseSelect {
  using Doubles = __m512d;
  using Bits = decltype(Doubles{} < Doubles{});
  static constexpr std::size_t kWidth = 8;
  static constexpr __mmask8 kAll = 0xFF;

  [[nodiscard, gnu::always_inline]] static Doubles sqrt(Doubles x) noexcept {
    return _mm512_mask_sqrt_pd(x, kAll, x);  // (the unmasked forms trip GCC 12's -Wuninitialized)
  }
  // b < a ? b : a and a < b ? b : a: MINPD and MAXPD return their second operand unless the first
  // is below (above) it.
  [[nodiscard, gnu::always_inline]] static Doubles min(Doubles a, Doubles b) noexcept {
    return _mm512_mask_min_pd(a, kAll, b, a);
  }
  [[nodiscard, gnu::always_inline]] static Doubles max(Doubles a, Doubles b) noexcept {
    return _mm512_mask_max_pd(a, kAll, b, a);
  }
  // Bit l set where lane l of m is.
  [[nodiscard, gnu::always_inline]] static unsigned set_lanes(Bits m) noexcept {
    return _mm512_test_epi64_mask(reinterpret_cast<__m512i>(m), reinterpret_cast<__m512i>(m));
  }
};

#elif defined(__AVX2__)

struct NativePart {
  using Doubles = __m256d;
  using Bits = decltype(Doubles{} < Doubles{});
  static constexpr std::size_t kWidth = 4;

  // The comparisons, as the operators compare (ordered, but for != ), as instructions.
  [[nodiscard, gnu::always_inline]] static Bits less(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm256_cmp_pd(a, b, _CMP_LT_OS));
  }
  [[nodiscard, gnu::always_inline]] static Bits less_equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm256_cmp_pd(a, b, _CMP_LE_OS));
  }
  [[nodiscard, gnu::always_inline]] static Bits equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm256_cmp_pd(a, b, _CMP_EQ_OQ));
  }
  [[nodiscard, gnu::always_inline]] static Bits not_equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm256_cmp_pd(a, b, _CMP_NEQ_UQ));
  }

  [[nodiscard, gnu::always_inline]] static Doubles sqrt(Doubles x) noexcept {
    return _mm256_sqrt_pd(x);
  }
  [[nodiscard, gnu::always_inline]] static Doubles select(Bits m, Doubles t, Doubles f) noexcept {
    return _mm256_blendv_pd(f, t, reinterpret_cast<Doubles>(m));  // by each lane's top bit
  }
  [[nodiscard, gnu::always_inline]] static Doubles min(Doubles a, Doubles b) noexcept {
    return _mm256_min_pd(b, a);
  }
  [[nodiscard, gnu::always_inline]] static Doubles max(Doubles a, Doubles b) noexcept {
    return _mm256_max_pd(b, a);
  }
  [[nodiscard, gnu::always_inline]] static unsigned set_lanes(Bits m) noexcept {
    return static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<Doubles>(m)));
  }
};

#elif defined(__SSE2__)

struct NativePart : BitwiseSelect {
  using Doubles = __m128d;
  using Bits = decltype(Doubles{} < Doubles{});
  static constexpr std::size_t kWidth = 2;

  // The comparisons, as the operators compare, as instructions: GCC would lower a mix of the
  // operators' masks piecewise.
  [[nodiscard, gnu::always_inline]] static Bits less(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm_cmplt_pd(a, b));
  }
  [[nodiscard, gnu::always_inline]] static Bits less_equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm_cmple_pd(a, b));
  }
  [[nodiscard, gnu::always_inline]] static Bits equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm_cmpeq_pd(a, b));
  }
  [[nodiscard, gnu::always_inline]] static Bits not_equal(Doubles a, Doubles b) noexcept {
    return reinterpret_cast<Bits>(_mm_cmpneq_pd(a, b));
  }

  [[nodiscard, gnu::always_inline]] static Doubles sqrt(Doubles x) noexcept {
    return _mm_sqrt_pd(x);
  }
  [[nodiscard, gnu::always_inline]] static Doubles min(Doubles a, Doubles b) noexcept {
    return _mm_min_pd(b, a);
  }
  [[nodiscard, gnu::always_inline]] static Doubles max(Doubles a, Doubles b) noexcept {
    return _mm_max_pd(b, a);
  }
  [[nodiscard, gnu::always_inline]] static unsigned set_lanes(Bits m) noexcept {
    return static_cast<unsigned>(_mm_movemask_pd(reinterpret_cast<Doubles>(m)));
  }
};

#elif defined(__ARM_NEON) && defined(__aarch64__)

struct NativePart : OperatorComparisons {
  using Doubles = float64x2_t;
  using Bits = decltype(Doubles{} < Doubles{});
  static constexpr std::size_t kWidth = 2;

  [[nodiscard, gnu::always_inline]] static Doubles sqrt(Doubles x) noexcept {
    return vsqrtq_f64(x);
  }
  [[nodiscard, gnu::always_inline]] static Doubles select(Bits m, Doubles t, Doubles f) noexcept {
    return vbslq_f64(reinterpret_cast<uint64x2_t>(m), t, f);
  }
  // NEON's FMIN and FMAX differ from std::min and std::max on NaN: compare and choose instead.
  [[nodiscard, gnu::always_inline]] static Doubles min(Doubles a, Doubles b) noexcept {
    return select(b < a, b, a);
  }
  [[nodiscard, gnu::always_inline]] static Doubles max(Doubles a, Doubles b) noexcept {
    return select(a < b, b, a);
  }
  [[nodiscard, gnu::always_inline]] static unsigned set_lanes(Bits m) noexcept {
    const uint64x2_t top = vshrq_n_u64(reinterpret_cast<uint64x2_t>(m), 63);
    return static_cast<unsigned>(vgetq_lane_u64(top, 0) | vgetq_lane_u64(top, 1) << 1);
  }
};

#else

// No known vector unit: the compiler lowers each operation as it can.
struct NativePart : OperatorComparisons, BitwiseSelect {
  using Doubles = double __attribute__((vector_size(16)));
  using Bits = decltype(Doubles{} < Doubles{});
  static constexpr std::size_t kWidth = 2;

  [[nodiscard, gnu::always_inline]] static Doubles sqrt(Doubles x) noexcept {
    return Doubles{std::sqrt(x[0]), std::sqrt(x[1])};
  }
  [[nodiscard, gnu::always_inline]] static Doubles min(Doubles a, Doubles b) noexcept {
    return select(b < a, b, a);
  }
  [[nodiscard, gnu::always_inline]] static Doubles max(Doubles a, Doubles b) noexcept {
    return select(a < b, b, a);
  }
  [[nodiscard, gnu::always_inline]] static unsigned set_lanes(Bits m) noexcept {
    return (m[0] != 0 ? 1u : 0u) | (m[1] != 0 ? 2u : 0u);
  }
};

#endif

}  // namespace
}  // namespace drivesweep
