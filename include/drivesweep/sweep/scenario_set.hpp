#pragma once
// The scenarios of a study's uncertainty block, addressed by index and computed on demand (no
// table is stored, so memory stays bounded whatever "samples" is). Scenario i is grid point
// i / samples of the scenario value lists (the last listed parameter fastest) with draw
// i % samples of the distributions. The same index gives the same values for every design.
//
// Draws: "sobol" takes point k of the Sobol sequence (sobol_sequence.hpp) over the
// distributions, each coordinate XOR-ed with a digital shift drawn from the seed (which keeps
// the points' stratification); "random" takes splitmix64 hashes of (seed, k, dimension). Either
// is turned into u = (53-bit integer + 1/2) / 2^53, strictly inside (0, 1), and u into a value
// by the distribution's inverse distribution function.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/sobol_sequence.hpp"
#include "drivesweep/study/uncertainty.hpp"

namespace drivesweep {

class ScenarioSet {
 public:
  // Precondition: u as the loader reads it (at most kSobolMaxDimensions distributions for
  // Sobol draws, fewer than 2^64 scenarios).
  explicit ScenarioSet(const Uncertainty& u);

  [[nodiscard]] std::uint64_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t parameter_count() const noexcept { return parameters_.size(); }
  [[nodiscard]] const UncertainParameter& parameter(std::size_t j) const noexcept {
    return parameters_[j];
  }
  // Scenario i's value of each uncertain parameter, in the block's order. Precondition:
  // i < size() and out.size() == parameter_count().
  void values(std::uint64_t i, std::span<double> out) const noexcept;
  // `design` with scenario i's values in place of its own.
  void apply(std::uint64_t i, Design& design) const noexcept;

 private:
  // The draw in (0, 1) of distribution number `dim` for sample k.
  [[nodiscard]] double draw(std::uint64_t k, std::size_t dim) const noexcept;

  std::vector<UncertainParameter> parameters_;
  std::uint64_t samples_ = 1;
  std::uint64_t seed_ = 0;
  Sampling sampling_ = Sampling::sobol;
  std::uint64_t size_ = 1;
  std::optional<SobolSequence> sobol_;
  std::vector<std::uint64_t> shifts_;  // the Sobol digital shift of each distribution
};

}  // namespace drivesweep
