#include "drivesweep/study/uncertainty.hpp"

#include <charconv>

#include "drivesweep/io/number_format.hpp"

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

std::string to_string(const RobustStatistic& s) {
  switch (s.kind) {
    case RobustStatistic::Kind::worst:
      return "worst";
    case RobustStatistic::Kind::mean:
      return "mean";
    case RobustStatistic::Kind::percentile:
      return "p" + format_value(s.percentile);
  }
  return "worst";
}

std::string statistic_label(const std::optional<RobustStatistic>& statistic,
                            std::string_view name) {
  if (!statistic) return std::string(name);
  return to_string(*statistic) + " " + std::string(name);
}

std::optional<RobustStatistic> parse_statistic(std::string_view s) {
  if (s == "worst") return RobustStatistic{RobustStatistic::Kind::worst, 0};
  if (s == "mean") return RobustStatistic{RobustStatistic::Kind::mean, 0};
  if (s.size() < 2 || s.front() != 'p') return std::nullopt;
  const std::string_view digits = s.substr(1);
  if (digits.front() < '0' || digits.front() > '9') return std::nullopt;
  double percentile = 0;
  const char* end = digits.data() + digits.size();
  const auto [stop, error] =
      std::from_chars(digits.data(), end, percentile, std::chars_format::fixed);
  if (error != std::errc{} || stop != end) return std::nullopt;
  return RobustStatistic{RobustStatistic::Kind::percentile, percentile};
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
