#include "drivesweep/report/result_columns.hpp"

#include <cmath>

#include "drivesweep/study/match_inputs.hpp"

namespace drivesweep {

std::vector<const ParameterInfo*> result_parameters(const Study& study) {
  std::vector<const ParameterInfo*> out;
  for (const ParameterInfo& p : parameter_table()) {
    if (!uses(study.simulation.model, p)) continue;
    if (!p.is_optional || study.axis(&p) != nullptr) out.push_back(&p);
  }
  return out;
}

std::vector<Metric> result_metrics(const Study& study) {
  std::vector<Metric> out;
  const bool heat_capacity = study.axis(find_parameter("motor_heat_capacity_j_per_k")) != nullptr;
  for (const MetricInfo& m : metric_table()) {
    if (is_belt_metric(m.metric)) {
      if (sets_belt_metric(study.constraints.belts, m.metric)) out.push_back(m.metric);
      continue;
    }
    if (!computes(study.simulation.model, m.metric)) continue;
    const bool load =
        m.metric == Metric::front_normal_load_n || m.metric == Metric::rear_normal_load_n;
    if (load && !study.base.has_cog()) continue;
    if (m.metric == Metric::sprint_temperature_rise_k && !heat_capacity) continue;
    if (is_match_model_metric(m.metric) && !lists_match_model_metric(study, m.metric)) continue;
    out.push_back(m.metric);
  }
  return out;
}

std::vector<const ParameterInfo*> varying_parameters(const Study& study) {
  std::vector<const ParameterInfo*> out;
  for (const ParameterAxis& a : study.axes) {
    bool varies = a.varies() || a.continuous;  // a continuous interval: an NLopt search's
    if (a.same_as != nullptr) {
      const ParameterAxis* src = study.axis(a.same_as);
      while (src != nullptr && src->same_as != nullptr) src = study.axis(src->same_as);
      varies = src != nullptr && (src->varies() || src->continuous);
    }
    if (varies) out.push_back(a.parameter);
  }
  return out;
}

std::optional<double> finite_or_none(double x) noexcept {
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace drivesweep

#include <algorithm>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::vector<Metric> key_metrics(const Study& study) {
  std::vector<Metric> out;
  auto add = [&](Metric m) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  };
  if (study.objective) add(study.objective->metric);
  // The tie-break beside it, where the study names one: what orders the designs that tie.
  if (study.objective && study.objective->then) add(study.objective->then->metric);
  if (study.distance_m) add(Metric::time_to_distance_s);
  for (Metric m : {Metric::top_speed_mph, Metric::pushing_force_robot_n, Metric::traction_ratio,
                   Metric::max_accel_g, Metric::wheel_speed_mismatch_percent}) {
    add(m);
  }
  if (study.simulation.model == DriveModel::physical) {
    // What the pack goes through in the sprint: its peak current, its sag, the charge used.
    for (Metric m : {Metric::peak_battery_current_a, Metric::min_battery_voltage_v,
                     Metric::sprint_charge_mah}) {
      add(m);
    }
  }
  // Over a match: how hot the windings get and how much of the pack it takes.
  for (Metric m : {Metric::match_peak_winding_temperature_c, Metric::match_charge_mah}) {
    if (study.simulation.match && lists_match_model_metric(study, m)) add(m);
  }
  if (const auto& belts = study.constraints.belts) {
    if (belts->front) add(Metric::front_belt_teeth);
    if (belts->rear) add(Metric::rear_belt_teeth);
  }
  for (const MetricLimit& l : study.constraints.limits) add(l.metric);
  return out;
}

std::string table_cell(Metric m, double value) {
  if (info(m).is_boolean) return value != 0.0 ? "yes" : "no";
  // A synced design's mismatch is round-off (1e-14 %): show it as the 0 it is.
  if (m == Metric::wheel_speed_mismatch_percent && std::fabs(value) < 1e-9) return "0";
  return format_cell(value, 5);
}

}  // namespace drivesweep
