#include "drivesweep/sweep/scenario_set.hpp"

#include <array>
#include <cassert>

#include "drivesweep/sweep/distribution_quantile.hpp"

namespace drivesweep {
namespace {

// splitmix64's output function (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014).
constexpr std::uint64_t mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

// A 64-bit hash of (seed, a, b): each input passes through a full mixing round.
constexpr std::uint64_t hash3(std::uint64_t seed, std::uint64_t a, std::uint64_t b) noexcept {
  return mix(mix(mix(seed + kGolden) ^ (a + kGolden)) ^ (b + kGolden));
}

// A 64-bit binary fraction as u in (0, 1): its top 53 bits plus one half.
constexpr double open_unit(std::uint64_t bits) noexcept {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1p-53;
}

}  // namespace

ScenarioSet::ScenarioSet(const Uncertainty& u)
    : parameters_(u.parameters), samples_(u.samples), seed_(u.seed), sampling_(u.sampling) {
  const std::size_t dims = u.distribution_count();
  size_ = samples_;
  for (const UncertainParameter& p : parameters_) {
    if (!p.distribution) size_ *= p.values.size();
  }
  if (dims > 0 && sampling_ == Sampling::sobol) {
    assert(dims <= kSobolMaxDimensions);
    sobol_.emplace(dims);
    for (std::size_t d = 0; d < dims; ++d) shifts_.push_back(hash3(seed_, ~std::uint64_t{0}, d));
  }
}

double ScenarioSet::draw(std::uint64_t k, std::size_t dim) const noexcept {
  if (sobol_) return open_unit(sobol_->coordinate_bits(k, dim) ^ shifts_[dim]);
  return open_unit(hash3(seed_, k, dim));
}

void ScenarioSet::values(std::uint64_t i, std::span<double> out) const noexcept {
  assert(i < size_ && out.size() == parameters_.size());
  const std::uint64_t sample = i % samples_;
  std::uint64_t grid = i / samples_;
  // The value lists, last one fastest: peel digits from the end.
  for (std::size_t j = parameters_.size(); j-- > 0;) {
    const UncertainParameter& p = parameters_[j];
    if (p.distribution) continue;
    out[j] = p.values[grid % p.values.size()];
    grid /= p.values.size();
  }
  std::size_t dim = 0;
  for (std::size_t j = 0; j < parameters_.size(); ++j) {
    const UncertainParameter& p = parameters_[j];
    if (!p.distribution) continue;
    out[j] = distribution_quantile(*p.distribution, p.parameter->hard, draw(sample, dim++));
  }
}

void ScenarioSet::apply(std::uint64_t i, Design& design) const noexcept {
  constexpr std::size_t kInline = 64;
  assert(parameters_.size() <= kInline);
  std::array<double, kInline> buffer{};
  const std::span<double> out(buffer.data(), parameters_.size());
  values(i, out);
  for (std::size_t j = 0; j < parameters_.size(); ++j) {
    design.*parameters_[j].parameter->member = out[j];
  }
}

}  // namespace drivesweep
