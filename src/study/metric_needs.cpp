#include "study/metric_needs.hpp"

#include "drivesweep/study/belt_drive.hpp"

namespace drivesweep {

std::string unmet_need(Metric m, const MetricInputs& given) {
  if (m == Metric::time_to_distance_s && !given.distance) {
    return "time_to_distance_s needs /objective/distance_ft or /objective/distance_m";
  }
  if ((m == Metric::front_normal_load_n || m == Metric::rear_normal_load_n) &&
      !given.centre_of_gravity) {
    return std::string(to_string(m)) +
           " needs cog_from_rear_contact_in and cog_to_front_contact_in";
  }
  if (is_belt_metric(m)) {
    const bool front = is_front_belt_metric(m);
    if (front ? given.front_belt : given.rear_belt) return {};
    return std::string(to_string(m)) + " needs /constraints/belts/" + (front ? "front" : "rear");
  }
  if (!computes(DriveModel::spec, m) && !given.physical_model) {
    return std::string(to_string(m)) +
           " needs \"model\": \"physical\" (the spec model does not compute it)";
  }
  if (is_match_model_metric(m)) return unmet_match_model_need(m, given.match_model);
  if (m == Metric::sprint_temperature_rise_k && !given.heat_capacity) {
    return "sprint_temperature_rise_k needs motor_heat_capacity_j_per_k";
  }
  return {};
}

}  // namespace drivesweep
