#pragma once
// Reads a metric name from a study file, shared by every section that names metrics.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/io/suggest.hpp"
#include "drivesweep/model/metrics.hpp"

namespace drivesweep {

// The metric `v` names; otherwise nullopt and `rule` says what is wrong (with a hint).
inline std::optional<Metric> metric_from_json(const nlohmann::json& v, std::string& rule) {
  if (!v.is_string()) {
    rule = "must be a metric name (a string)";
    return std::nullopt;
  }
  const std::string name = v.get<std::string>();
  if (auto m = parse_metric(name)) return m;
  std::vector<std::string_view> names;
  for (const auto& mi : metric_table()) names.push_back(mi.name);
  std::string hint = did_you_mean(name, names);
  if (hint.empty()) hint = "; see the metric names in product.md";
  rule = "not a metric" + hint;
  return std::nullopt;
}

}  // namespace drivesweep
