#include "drivesweep/report/json_values.hpp"

#include <cmath>

#include "drivesweep/report/result_columns.hpp"

namespace drivesweep {

nlohmann::ordered_json parameters_json(const Design& d,
                                       const std::vector<const ParameterInfo*>& which) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ParameterInfo* p : which) {
    const double value = d.*p->member;
    // Tooth counts are whole. One beyond 2^53 (say 1e300, which "> 0" accepts) is written as
    // the double it is: casting it to long long is undefined (it printed a negative count).
    if (p->is_integer && std::fabs(value) <= 9007199254740992.0) {
      j[std::string(p->name)] = static_cast<long long>(value);
    } else {
      j[std::string(p->name)] = value;
    }
  }
  return j;
}

nlohmann::ordered_json metrics_json(const Metrics& m, const std::vector<Metric>& which) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (Metric metric : which) {
    const std::string name(to_string(metric));
    if (info(metric).is_boolean) {
      j[name] = m[metric] != 0.0;
    } else if (auto v = finite_or_none(m[metric])) {
      j[name] = *v;
    } else {
      j[name] = nullptr;
    }
  }
  return j;
}

}  // namespace drivesweep
