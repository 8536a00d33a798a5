#include "study/design_values.hpp"

#include <algorithm>
#include <set>

namespace drivesweep {

std::optional<std::vector<double>> DesignValues::of(const ParameterAxis& axis) const {
  const ParameterAxis* at = &axis;
  std::set<const ParameterInfo*> visited;
  while (at->same_as != nullptr) {
    if (!visited.insert(at->parameter).second) return std::nullopt;
    const ParameterAxis* next = study_.axis(at->same_as);
    if (next == nullptr) {  // left out of the study, or it failed to read
      if (givens_.parameter(at->same_as->name)) return std::nullopt;
      const double table5 = study_.base.*at->same_as->member;
      if (table5 < 0.0) return std::nullopt;  // p or q, not given: a rule of its own says so
      return std::vector<double>{table5};
    }
    at = next;
  }
  return at->continuous ? std::vector<double>{at->from, at->to} : at->values;
}

std::optional<double> DesignValues::extreme(const char* name, bool largest) const {
  const ParameterInfo* p = find_parameter(name);
  const ParameterAxis* a = study_.axis(p);
  if (a == nullptr) {
    return givens_.parameter(name) ? std::nullopt : std::optional(study_.base.*p->member);
  }
  const auto values = of(*a);
  if (!values || values->empty()) return std::nullopt;
  return largest ? *std::max_element(values->begin(), values->end())
                 : *std::min_element(values->begin(), values->end());
}

}  // namespace drivesweep
