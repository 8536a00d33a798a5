#include "drivesweep/sweep/rank_key.hpp"

#include <bit>
#include <cstdint>

namespace drivesweep {

double rounded_to_40_bits(double x) noexcept {
  // Half to even, on the bits: the low 13 of the 52 stored fraction bits go, and a carry out of
  // the fraction gives the next power of two. (Subnormals, which no objective reaches, round at
  // the same bit.)
  constexpr int kDropped = 52 - 39;  // 40 significant bits, the implicit one among them
  constexpr std::uint64_t kLow = (std::uint64_t{1} << kDropped) - 1;
  constexpr std::uint64_t kHalf = std::uint64_t{1} << (kDropped - 1);
  auto bits = std::bit_cast<std::uint64_t>(x);
  const std::uint64_t low = bits & kLow;
  bits &= ~kLow;
  if (low > kHalf || (low == kHalf && (bits >> kDropped & 1) != 0)) bits += kLow + 1;
  return std::bit_cast<double>(bits);
}

}  // namespace drivesweep
