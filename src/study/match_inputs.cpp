#include "drivesweep/study/match_inputs.hpp"

#include <algorithm>

namespace drivesweep {
namespace {

// The match model's own parameters: any of them given asks for its metrics.
constexpr std::string_view kMatchModelParameters[] = {
    "motor_winding_to_case_k_per_w",
    "motor_case_to_ambient_k_per_w",
    "motor_case_heat_capacity_j_per_k",
    "motor_resistance_temperature_coefficient_per_k",
    "ambient_temperature_c",
    "motor_max_winding_temperature_c",
    "battery_capacity_mah",
    "wheelbase_in",
    "track_width_in",
    "yaw_inertia_kg_m2"};

bool study_gives(const Study& study, std::string_view name) {
  const ParameterInfo* p = find_parameter(name);
  return p != nullptr && (study.axis(p) != nullptr || !is_not_given(*p, study.base.*p->member));
}

bool names_match_model_metric(const Study& study) {
  auto named = [](Metric m) { return is_match_model_metric(m); };
  if (std::ranges::any_of(study.constraints.limits,
                          [&](const MetricLimit& l) { return named(l.metric); })) {
    return true;
  }
  if (study.objective && named(study.objective->metric)) return true;
  if (study.objective && study.objective->then && named(study.objective->then->metric)) {
    return true;
  }
  return std::ranges::any_of(study.report.pareto,
                             [&](const ParetoMetric& p) { return named(p.metric); });
}

}  // namespace

MatchModelInputs match_model_inputs(const Study& study) {
  MatchModelInputs in;
  in.match = study.simulation.match != nullptr;
  for (std::string_view name : kThermalNetworkParameters) {
    if (!study_gives(study, name)) {
      in.missing_thermal = name;
      break;
    }
  }
  in.winding_limit = study_gives(study, "motor_max_winding_temperature_c");
  in.battery_capacity = study_gives(study, "battery_capacity_mah");
  in.footprint = study_gives(study, "wheelbase_in") && study_gives(study, "track_width_in");
  in.any_parameter = std::ranges::any_of(kMatchModelParameters, [&](std::string_view name) {
    return study.axis(find_parameter(name));
  });
  return in;
}

MatchModelInputs match_model_inputs(const Design& d, const SimulationSettings& s) {
  MatchModelInputs in;
  in.match = s.match != nullptr;
  if (!(d.motor_winding_to_case_k_per_w > 0.0)) {
    in.missing_thermal = kThermalNetworkParameters[0];
  } else if (!(d.motor_case_to_ambient_k_per_w > 0.0)) {
    in.missing_thermal = kThermalNetworkParameters[1];
  } else if (!(d.motor_heat_capacity_j_per_k > 0.0)) {
    in.missing_thermal = kThermalNetworkParameters[2];
  } else if (!(d.motor_case_heat_capacity_j_per_k > 0.0)) {
    in.missing_thermal = kThermalNetworkParameters[3];
  }
  in.winding_limit = d.has_winding_limit();
  in.battery_capacity = d.has_battery_capacity();
  in.footprint = d.has_footprint();
  in.any_parameter = s.match_model_metrics;
  return in;
}

std::string unmet_match_model_need(Metric m, const MatchModelInputs& given) {
  if (!is_match_model_metric(m)) return {};
  const std::string name(to_string(m));
  const bool turn = m == Metric::turn_force_ratio || m == Metric::pivot_turn_rate_deg_per_s ||
                    m == Metric::pivot_180_time_s;
  if (turn && !given.footprint) {
    return name + " needs wheelbase_in and track_width_in (the wheels' footprint)";
  }
  if (is_match_metric(m) && !given.match) {
    return name + " needs a \"match\" block (its duration and cycle of segments)";
  }
  const bool to_limit =
      m == Metric::push_time_to_winding_limit_s || m == Metric::match_winding_limit_time_s;
  if (m == Metric::push_time_to_winding_limit_s && !given.missing_thermal.empty()) {
    return name + " needs " + std::string(given.missing_thermal) + " (the motor's thermal network)";
  }
  if (to_limit && !given.winding_limit) {
    return name + " needs motor_max_winding_temperature_c (the windings' limit)";
  }
  if (m == Metric::match_battery_used_fraction && !given.battery_capacity) {
    return name + " needs battery_capacity_mah (the pack's capacity)";
  }
  return {};
}

bool wants_match_model_metrics(const Study& study, const MatchModelInputs& given) {
  return study.simulation.model == DriveModel::physical &&
         (given.match || given.any_parameter || names_match_model_metric(study));
}

bool lists_match_model_metric(const Study& study, Metric m) {
  return study.simulation.match_model_metrics &&
         unmet_match_model_need(m, match_model_inputs(study)).empty();
}

}  // namespace drivesweep
