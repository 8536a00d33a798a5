#include "study/part_axes.hpp"

#include <algorithm>
#include <set>
#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/suggest.hpp"

namespace drivesweep {
namespace {

// The indices of the parts `v` names, in its order; nullopt after reporting a problem.
std::optional<std::vector<std::size_t>> chosen_parts(const PartKind& kind, const JsonField& v) {
  std::vector<std::size_t> chosen;
  if (v.json().is_string() && v.json().get<std::string>() == "all") {
    for (std::size_t i = 0; i < kind.parts.size(); ++i) chosen.push_back(i);
    return chosen;
  }
  std::vector<JsonField> names;
  if (v.json().is_array()) {
    names = v.elements();
    if (names.empty()) {
      v.value_problem("must name at least one part of \"" + kind.name + "\"");
      return std::nullopt;
    }
  } else {
    names.push_back(v);
  }
  std::vector<std::string_view> candidates;
  for (const Part& p : kind.parts) candidates.push_back(p.name);
  bool ok = true;
  std::set<std::size_t> seen;
  for (const JsonField& n : names) {
    const auto name =
        n.string("must be a part name of \"" + kind.name + "\", a list of them, or \"all\"");
    if (!name) {
      ok = false;
      continue;
    }
    const Part* part = kind.find(*name);
    if (part == nullptr) {
      n.value_problem("not a part of \"" + kind.name + "\"" + did_you_mean(*name, candidates));
      ok = false;
      continue;
    }
    const auto i = static_cast<std::size_t>(part - kind.parts.data());
    if (!seen.insert(i).second) {
      n.value_problem("is listed twice; list each part once");
      ok = false;
      continue;
    }
    chosen.push_back(i);
  }
  if (!ok) return std::nullopt;
  return chosen;
}

}  // namespace

std::optional<std::vector<ParameterAxis>> read_part_axis(const PartKind& kind, const JsonField& v) {
  const auto chosen = chosen_parts(kind, v);
  if (!chosen) return std::nullopt;
  std::string written = kind.name + ":";
  for (const std::size_t i : *chosen) {
    written += (i == chosen->front() ? " " : ", ") + kind.parts[i].name;
  }
  std::vector<ParameterAxis> axes;
  for (std::size_t j = 0; j < kind.parameters.size(); ++j) {
    ParameterAxis axis;
    axis.parameter = kind.parameters[j];
    axis.written = written;
    for (const std::size_t i : *chosen) axis.values.push_back(kind.parts[i].values[j]);
    axis.from = *std::ranges::min_element(axis.values);
    axis.to = *std::ranges::max_element(axis.values);
    if (j == 0) {
      axis.part_kind = kind.name;
      axis.part_per_motor = kind.is_motor();
      for (const std::size_t i : *chosen) {
        axis.part_names.push_back(kind.parts[i].name);
        axis.part_mass_g.push_back(kind.parts[i].mass_g.value_or(0.0));
        axis.part_per_robot.push_back(kind.parts[i].per_robot);
      }
    } else {
      axis.zipped_with = kind.parameters.front();
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

}  // namespace drivesweep
