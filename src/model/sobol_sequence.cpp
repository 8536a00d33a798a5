#include "drivesweep/model/sobol_sequence.hpp"

#include <cassert>

namespace drivesweep {
namespace {

// One row of Joe and Kuo's table: the degree s of the primitive polynomial, its coefficients a
// (the inner ones, as a binary number) and the initial direction numbers m_1..m_s.
struct DirectionRow {
  unsigned degree;
  unsigned coefficients;
  std::array<std::uint64_t, 7> initial;
};

// Dimensions 2..32 of new-joe-kuo-6.21201 (dimension 1 is the van der Corput sequence).
constexpr std::array<DirectionRow, kSobolMaxDimensions - 1> kJoeKuo{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},
}};

constexpr unsigned kBits = 64;

// m_k for k = 1..64 from the recurrence
//   m_k = 2 a_1 m_{k-1} ^ 4 a_2 m_{k-2} ^ ... ^ 2^{s-1} a_{s-1} m_{k-s+1} ^ 2^s m_{k-s} ^ m_{k-s},
// stored as v_k = m_k / 2^k in 64-bit fixed point.
std::array<std::uint64_t, 64> directions_of(const DirectionRow& row) {
  std::array<std::uint64_t, 64> m{};
  const unsigned s = row.degree;
  for (unsigned k = 0; k < kBits; ++k) {
    if (k < s) {
      m[k] = row.initial[k];
      continue;
    }
    std::uint64_t next = m[k - s] ^ (m[k - s] << s);
    for (unsigned j = 1; j < s; ++j) {
      if ((row.coefficients >> (s - 1 - j)) & 1U) next ^= m[k - j] << j;
    }
    m[k] = next;
  }
  std::array<std::uint64_t, 64> v{};
  for (unsigned k = 0; k < kBits; ++k) v[k] = m[k] << (kBits - 1 - k);
  return v;
}

std::array<std::uint64_t, 64> van_der_corput_directions() {
  std::array<std::uint64_t, 64> v{};
  for (unsigned k = 0; k < kBits; ++k) v[k] = std::uint64_t{1} << (kBits - 1 - k);
  return v;
}

}  // namespace

SobolSequence::SobolSequence(std::size_t dimensions) {
  assert(dimensions >= 1 && dimensions <= kSobolMaxDimensions);
  directions_.reserve(dimensions);
  directions_.push_back(van_der_corput_directions());
  for (std::size_t d = 1; d < dimensions; ++d) directions_.push_back(directions_of(kJoeKuo[d - 1]));
}

std::uint64_t SobolSequence::coordinate_bits(std::uint64_t index, std::size_t d) const noexcept {
  // Point i is the XOR of the directions at the set bits of its Gray code i ^ (i >> 1).
  const std::array<std::uint64_t, 64>& v = directions_[d];
  std::uint64_t gray = index ^ (index >> 1);
  std::uint64_t x = 0;
  for (unsigned k = 0; gray != 0; ++k, gray >>= 1) {
    if (gray & 1U) x ^= v[k];
  }
  return x;
}

double SobolSequence::coordinate(std::uint64_t index, std::size_t d) const noexcept {
  return static_cast<double>(coordinate_bits(index, d) >> 11) * 0x1p-53;
}

}  // namespace drivesweep
