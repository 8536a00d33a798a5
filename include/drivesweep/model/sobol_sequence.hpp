#pragma once
// The Sobol low-discrepancy sequence in base 2 with Joe and Kuo's direction numbers
// (new-joe-kuo-6.21201, S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better
// two-dimensional projections", SIAM J. Sci. Comput. 30, 2008), points in Gray-code order
// (Antonov and Saleev): point 0 is the origin, then 1/2, then ..., as in their reference code.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace drivesweep {

// The dimensions the direction numbers typed in sobol_sequence.cpp cover.
inline constexpr std::size_t kSobolMaxDimensions = 32;

class SobolSequence {
 public:
  // Precondition: 1 <= dimensions <= kSobolMaxDimensions.
  explicit SobolSequence(std::size_t dimensions);

  [[nodiscard]] std::size_t dimensions() const noexcept { return directions_.size(); }
  // Coordinate d of point `index` as a 64-bit binary fraction (the value times 2^64); exact.
  [[nodiscard]] std::uint64_t coordinate_bits(std::uint64_t index, std::size_t d) const noexcept;
  // The same coordinate in [0, 1), rounded down to 53 bits.
  [[nodiscard]] double coordinate(std::uint64_t index, std::size_t d) const noexcept;

 private:
  std::vector<std::array<std::uint64_t, 64>> directions_;  // v_k = m_k / 2^k, as 64-bit fractions
};

}  // namespace drivesweep
