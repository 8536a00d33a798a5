#include "drivesweep/model/sobol_sequence.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace drivesweep {
namespace {

// The first eight points, by hand from Joe and Kuo's definition: direction numbers
// v_k = m_k / 2^k with m_k = 2 a_1 m_{k-1} ^ ... ^ 2^s m_{k-s} ^ m_{k-s}, and point i the XOR of
// v_k over the set bits k of the Gray code i ^ (i >> 1) (gray(0..7) = 0, 1, 3, 2, 6, 7, 5, 4).
//   dimension 1: v = 1/2, 1/4, 1/8                  (van der Corput)
//   dimension 2: s = 1, m = 1, 3, 5:  v = .5, .75, .625
//   dimension 3: s = 2, a = 1, m = 1, 3, 3:  v = .5, .75, .375
//   dimension 4: s = 3, a = 1, m = 1, 3, 1:  v = .5, .75, .125
TEST(SobolSequence, FirstEightPointsAreJoeKuosSequence) {
  constexpr std::array<std::array<double, 8>, 4> kExpected{{
      {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125},
      {0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625},
      {0, 0.5, 0.25, 0.75, 0.625, 0.125, 0.875, 0.375},
      {0, 0.5, 0.25, 0.75, 0.875, 0.375, 0.625, 0.125},
  }};
  const SobolSequence sobol(4);
  for (std::size_t d = 0; d < 4; ++d) {
    for (std::uint64_t i = 0; i < 8; ++i) {
      EXPECT_EQ(sobol.coordinate(i, d), kExpected[d][i])
          << "dimension " << d + 1 << ", point " << i;
    }
  }
}

// Dimension 3 beyond its initial direction numbers: m_4 = 2*3 ^ 4*3 ^ 3 = 9, v_4 = 9/16;
// point 8 has Gray code 12 (bits 3 and 4): v_3 ^ v_4 = 0.0110 ^ 0.1001 = 0.1111 in binary.
TEST(SobolSequence, RecurrenceGivesLaterDirectionNumbers) {
  const SobolSequence sobol(3);
  EXPECT_EQ(sobol.coordinate(8, 2), 0.9375);
}

// Every dimension's first 2^m points put exactly one point in each interval [k, k+1) / 2^m: a
// wrong direction number (an even m_k, a wrong recurrence) breaks it.
TEST(SobolSequence, EveryDimensionStratifiesItsFirstPowerOfTwoPoints) {
  const SobolSequence sobol(kSobolMaxDimensions);
  for (std::size_t d = 0; d < kSobolMaxDimensions; ++d) {
    for (unsigned m = 1; m <= 10; ++m) {
      const std::uint64_t n = std::uint64_t{1} << m;
      std::vector<int> hits(n, 0);
      for (std::uint64_t i = 0; i < n; ++i) ++hits[sobol.coordinate_bits(i, d) >> (64 - m)];
      for (std::uint64_t k = 0; k < n; ++k) {
        ASSERT_EQ(hits[k], 1) << "dimension " << d + 1 << ", 2^" << m << " points, bin " << k;
      }
    }
  }
}

// Dimensions 1 and 2 form a (0, m, 2)-net: each of the 2^m boxes 2^-a by 2^-(m-a) holds one of
// the first 2^m points.
TEST(SobolSequence, FirstTwoDimensionsFormANet) {
  const SobolSequence sobol(2);
  constexpr unsigned m = 8;
  constexpr std::uint64_t n = std::uint64_t{1} << m;
  for (unsigned a = 0; a <= m; ++a) {
    std::vector<int> hits(n, 0);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t x = a == 0 ? 0 : sobol.coordinate_bits(i, 0) >> (64 - a);
      const std::uint64_t y = a == m ? 0 : sobol.coordinate_bits(i, 1) >> (64 - (m - a));
      ++hits[(x << (m - a)) | y];
    }
    for (std::uint64_t k = 0; k < n; ++k) ASSERT_EQ(hits[k], 1) << "a = " << a << ", box " << k;
  }
}

}  // namespace
}  // namespace drivesweep
