#include <string>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

double yaw_inertia(const Design& d) noexcept {
  if (d.yaw_inertia_kg_m2 > 0.0) return d.yaw_inertia_kg_m2;
  const double mass_kg = d.total_weight_lb * units::kKgPerLb;
  const double length_m = d.wheelbase_in * units::kMetresPerInch;
  const double width_m = d.track_width_in * units::kMetresPerInch;
  return mass_kg * (length_m * length_m + width_m * width_m) / 12.0;
}

std::vector<RangeProblem> match_problems(const Design& d, const Match& m) {
  std::vector<RangeProblem> out;
  const auto require = [&](double value, const char* name, const char* what) {
    if (!(value > 0.0)) out.push_back({name, value, std::string("must be given: ") + what});
  };
  const char* thermal = "a match needs the motor's thermal network";
  require(d.motor_winding_to_case_k_per_w, "motor_winding_to_case_k_per_w", thermal);
  require(d.motor_case_to_ambient_k_per_w, "motor_case_to_ambient_k_per_w", thermal);
  require(d.motor_heat_capacity_j_per_k, "motor_heat_capacity_j_per_k", thermal);
  require(d.motor_case_heat_capacity_j_per_k, "motor_case_heat_capacity_j_per_k", thermal);
  bool turns = false;
  for (const MatchSegment& s : m.cycle) turns = turns || s.kind == MatchSegment::Kind::turn;
  if (turns) {
    const char* footprint = "a turn in the match needs the wheels' footprint";
    require(d.wheelbase_in, "wheelbase_in", footprint);
    require(d.track_width_in, "track_width_in", footprint);
  }
  return out;
}

}  // namespace drivesweep
