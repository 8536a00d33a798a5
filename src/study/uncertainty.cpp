#include "drivesweep/study/uncertainty.hpp"

namespace drivesweep {

std::string_view to_string(DistributionKind kind) noexcept {
  switch (kind) {
    case DistributionKind::uniform:
      return "uniform";
    case DistributionKind::normal:
      return "normal";
    case DistributionKind::triangular:
      return "triangular";
  }
  return "uniform";
}

std::optional<DistributionKind> parse_distribution_kind(std::string_view s) noexcept {
  for (const auto k :
       {DistributionKind::uniform, DistributionKind::normal, DistributionKind::triangular}) {
    if (s == to_string(k)) return k;
  }
  return std::nullopt;
}

std::string_view to_string(Sampling sampling) noexcept {
  return sampling == Sampling::sobol ? "sobol" : "random";
}

std::optional<Sampling> parse_sampling(std::string_view s) noexcept {
  for (const auto k : {Sampling::sobol, Sampling::random}) {
    if (s == to_string(k)) return k;
  }
  return std::nullopt;
}

std::size_t Uncertainty::distribution_count() const noexcept {
  std::size_t n = 0;
  for (const UncertainParameter& p : parameters) n += p.distribution.has_value() ? 1U : 0U;
  return n;
}

double Uncertainty::scenario_count() const noexcept {
  double n = static_cast<double>(samples);
  for (const UncertainParameter& p : parameters) {
    if (!p.distribution) n *= static_cast<double>(p.values.size());
  }
  return n;
}

}  // namespace drivesweep
