#include "study/study_givens.hpp"

#include "study/match_section.hpp"

namespace drivesweep {

bool StudyGivens::parameter(std::string_view name) const {
  const auto params = root.member("parameters");
  return (params && params->has(name)) || set_by_parts.contains(std::string(name));
}

bool StudyGivens::belt(std::string_view axle) const {
  const auto constraints = root.member("constraints");
  const auto belts = constraints ? constraints->member("belts") : std::nullopt;
  return belts && belts->has(axle);
}

JsonPlace StudyGivens::parameter_place(std::string_view name) const {
  return root.place().child("parameters").child(name);
}

std::string StudyGivens::model_rule(DriveModel model, const ParameterInfo& info) const {
  return model_unread ? std::string() : model_rule_violation(model, info);
}

MetricInputs StudyGivens::metric_inputs(const Study& study) const {
  const DriveModel model = study.simulation.model;
  return {.distance = study.distance_m.has_value(),
          .centre_of_gravity =
              parameter("cog_from_rear_contact_in") && parameter("cog_to_front_contact_in"),
          .physical_model = model == DriveModel::physical || model_unread,
          .heat_capacity = parameter("motor_heat_capacity_j_per_k"),
          .front_belt = belt("front"),
          .rear_belt = belt("rear"),
          .match_model = given_match_model_inputs(root, study)};
}

}  // namespace drivesweep
