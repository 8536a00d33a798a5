#include "drivesweep/io/design_writer.hpp"

#include <nlohmann/json.hpp>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

std::string design_json(const std::string& name, const Design& d, const SimulationSettings& s) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  const Design defaults;
  for (const ParameterInfo& p : parameter_table()) {
    if (!uses(s.model, p)) continue;
    if (p.is_optional && d.*p.member == defaults.*p.member) continue;
    params[std::string(p.name)] = d.*p.member;
  }
  nlohmann::ordered_json j;
  j["name"] = name;
  if (s.model != DriveModel::spec) j["model"] = std::string(to_string(s.model));
  j["parameters"] = std::move(params);
  j["simulation"] = {{"method", std::string(to_string(s.method))},
                     {"time_step_s", s.time_step_s},
                     {"total_time_s", s.total_time_s}};
  return j.dump(2) + "\n";
}

}  // namespace drivesweep
