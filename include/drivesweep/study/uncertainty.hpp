#pragma once
// A study's "uncertainty" block (docs/study-format.md): parameters that are not design
// choices, each given as scenario values (combined as a grid of scenarios) or as a distribution
// sampled "samples" times with "seed". Every design is judged on the same scenarios.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

// Enumerators equal their JSON strings.
enum class DistributionKind { uniform, normal, triangular };
enum class Sampling { sobol, random };

[[nodiscard]] std::string_view to_string(DistributionKind kind) noexcept;
[[nodiscard]] std::optional<DistributionKind> parse_distribution_kind(std::string_view s) noexcept;
[[nodiscard]] std::string_view to_string(Sampling sampling) noexcept;
[[nodiscard]] std::optional<Sampling> parse_sampling(std::string_view s) noexcept;

// uniform on [from, to]; normal(mean, sd) truncated to the parameter's rule and hard bounds;
// triangular on [from, to] with its peak at mode.
struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double from = 0, to = 0, mode = 0;  // uniform, triangular
  double mean = 0, sd = 0;            // normal
};

// One uncertain parameter: its scenario values, or a distribution.
struct UncertainParameter {
  const ParameterInfo* parameter = nullptr;
  std::vector<double> values;  // scenario values, in the study's order; empty for a distribution
  std::optional<Distribution> distribution;
  std::string written;  // how the study wrote it, e.g. "[0.7, 0.9, 1.1]" or "normal(0.9, 0.1)"
};

// How a design's objective values across the scenarios make one number to rank by ("statistic"):
// the worst of them, their mean, or their pNN percentile by nearest rank (the smallest value with
// at least NN % of the values at or below it: sorted value number ceil(NN / 100 * S), counting
// from 1, of S values). A scenario in which the objective is not reached gives the worst value
// there is (+inf when minimising, -inf when maximising).
struct RobustStatistic {
  enum class Kind { worst, mean, percentile };
  Kind kind = Kind::worst;
  double percentile = 0;  // Kind::percentile: NN, in (0, 100]

  friend bool operator==(const RobustStatistic&, const RobustStatistic&) = default;
};

// "worst", "mean" or "p" and the percentile as written ("p90", "p97.5").
[[nodiscard]] std::string to_string(const RobustStatistic& s);
// The statistic a string names, whatever its percentile (nullopt unless it is "worst", "mean"
// or "p" followed by a decimal number); the caller checks the percentile's range.
[[nodiscard]] std::optional<RobustStatistic> parse_statistic(std::string_view s);
// How a value across the scenarios is labelled: its statistic, a space and the name of what it
// is of ("worst time_to_distance_s", "p97.5 Top speed"); the name alone without a statistic (a
// study without an uncertainty block has none).
[[nodiscard]] std::string statistic_label(const std::optional<RobustStatistic>& statistic,
                                          std::string_view name);

// The most scenarios a study may judge each design in ("samples", and the scenarios its value
// lists and draws make together). Each design is judged in every one: at about 23 ns per
// (design, scenario) pair (the exact method through the lanes; Euler at a fine step is far
// slower) 1e6 scenarios cost 23 ms per design; a percentile keeps one value per scenario for each
// of the kBatchLanes designs judged side by side (64 MB per thread at 1e6); and the sampling
// error of a share or a percentile from N draws, at most 0.5 / sqrt(N), is 0.05 % at 1e6, far
// below what the model itself can resolve: more draws would buy time and memory, not accuracy.
inline constexpr std::uint64_t kMaxScenarios = 1000000;

// A run whose (design, scenario) pairs, counted over the raw grid, pass this is warned about by
// `validate`: about 4 minutes on one core at 23 ns a pair (far longer with Euler or the physical
// model), and raw designs only bound the designs judged (those meeting the geometric
// constraints).
inline constexpr double kLargeRunPairs = 1e10;

struct Uncertainty {
  // In parameter_table order: the scenario value lists first form a grid (the last listed
  // parameter fastest), and each grid point is crossed with the `samples` draws.
  std::vector<UncertainParameter> parameters;
  std::uint64_t samples = 1;  // draws of the distributions (1 when there are none)
  std::uint64_t seed = 0;
  Sampling sampling = Sampling::sobol;

  // How many distributions the draws sample (the dimension of the Sobol points).
  [[nodiscard]] std::size_t distribution_count() const noexcept;
  // The number of scenarios: the product of the value lists' sizes times `samples`.
  [[nodiscard]] double scenario_count() const noexcept;
};

}  // namespace drivesweep
