#include "drivesweep/io/name_hint.hpp"

#include <algorithm>
#include <vector>

#include "drivesweep/io/suggest.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"

namespace drivesweep {
namespace {

std::string_view kind_name(NameKind kind) {
  return kind == NameKind::parameter ? "parameter" : "metric";
}

// The names of one kind, in their table's order.
std::vector<std::string_view> names(NameKind kind) {
  std::vector<std::string_view> out;
  if (kind == NameKind::parameter) {
    for (const ParameterInfo& p : parameter_table()) out.push_back(p.name);
  } else {
    for (const MetricInfo& m : metric_table()) out.push_back(m.name);
  }
  return out;
}

}  // namespace

std::string unknown_name_hint(std::string_view word, NameKind wanted) {
  const NameKind other = wanted == NameKind::parameter ? NameKind::metric : NameKind::parameter;
  const std::string see = "see drivesweep list " + std::string(kind_name(wanted)) + "s";
  const std::vector<std::string_view> others = names(other);
  if (std::find(others.begin(), others.end(), word) != others.end()) {
    return "; \"" + std::string(word) + "\" is a " + std::string(kind_name(other)) + ", not a " +
           std::string(kind_name(wanted)) + " (" + see + ")";
  }
  // The wanted kind first: a tie goes to it.
  std::vector<std::string_view> candidates = names(wanted);
  const std::size_t wanted_count = candidates.size();
  candidates.insert(candidates.end(), others.begin(), others.end());
  const auto match = closest_match(word, candidates);
  if (!match) return "; " + see;
  const bool is_other = std::find(candidates.begin() + static_cast<std::ptrdiff_t>(wanted_count),
                                  candidates.end(), *match) != candidates.end();
  return "; did you mean " + (is_other ? "the " + std::string(kind_name(other)) + " " : "") + "\"" +
         std::string(*match) + "\"? (" + see + ")";
}

}  // namespace drivesweep
