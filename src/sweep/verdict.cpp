#include "drivesweep/sweep/verdict.hpp"

#include "drivesweep/study/study_description.hpp"

namespace drivesweep {

std::string_view to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::feasible:
      return "feasible";
    case Verdict::ride_height:
      return "ride_height";
    case Verdict::wheel_speed_match:
      return "wheel_speed_match";
    case Verdict::belt:
      return "belt";
    case Verdict::weight:
      return "weight";
    case Verdict::limits:
      return "limits";
    case Verdict::unreachable:
      return "unreachable";
  }
  return "";
}

std::string rejection_name(const Study& study, const Rejection& r) {
  if (r.verdict == Verdict::limits) return limit_name(study.constraints.limits[r.limit]);
  return std::string(to_string(r.verdict));
}

}  // namespace drivesweep
