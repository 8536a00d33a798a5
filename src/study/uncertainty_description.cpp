#include "drivesweep/study/uncertainty_description.hpp"

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::vector<std::string> describe_uncertainty(const Study& study) {
  const Uncertainty& u = *study.uncertainty;
  const double draws = u.distribution_count() > 0 ? static_cast<double>(u.samples) : 1.0;
  const double from_values = u.scenario_count() / draws;
  std::string how;
  if (from_values > 1.0 || u.distribution_count() == 0) {
    how = format_value(from_values) + " value combinations";
  }
  if (u.distribution_count() > 0) {
    how += (how.empty() ? "" : " x ") + format_value(draws) + " " +
           std::string(to_string(u.sampling)) + " draws, seed " + std::to_string(u.seed);
  }
  std::vector<std::string> lines{format_value(u.scenario_count()) +
                                 " scenarios, the same for every design (" + how + ")"};
  for (const UncertainParameter& p : u.parameters) {
    lines.push_back(std::string(p.parameter->name) + ": " + p.written + " (nominal " +
                    format_value(study.base.*p.parameter->member) + ")");
  }
  return lines;
}

}  // namespace drivesweep
