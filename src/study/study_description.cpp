#include "drivesweep/study/study_description.hpp"

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

std::string describe_objective(const Study& study) {
  if (!study.objective) return "none";
  std::string s = std::string(study.objective->maximize ? "maximize " : "minimize ") +
                  std::string(to_string(study.objective->metric));
  if (study.distance_m) {
    const double ft = *study.distance_m / units::kMetresPerFoot;
    s += " over " + format_significant(ft, 6) + " ft (" + format_significant(*study.distance_m, 6) +
         " m)";
  }
  if (study.objective->statistic) {
    s += ", the " + to_string(*study.objective->statistic) + " across the scenarios";
  }
  if (const auto& then = study.objective->then) {
    s += std::string("; on a tie, ") + (then->maximize ? "maximize " : "minimize ") +
         std::string(to_string(then->metric));
    if (study.objective->statistic) s += " (its " + to_string(*study.objective->statistic) + ")";
  }
  return s;
}

namespace {

// "5 mm pitch, a stock length (3 listed) at 3.25 in between the shafts, within 0.05 in".
std::string describe_belt(const BeltDrive& b) {
  const std::string lengths =
      b.any_length() ? std::string("any whole number of teeth")
                     : "a stock length (" + std::to_string(b.lengths_teeth.size()) + " listed)";
  return format_value(b.pitch_mm) + " mm pitch, " + lengths + " at " +
         format_value(b.center_distance_in) + " in between the shafts, within " +
         format_value(b.tolerance_in) + " in";
}

}  // namespace

std::vector<std::string> describe_constraints(const Study& study) {
  std::vector<std::string> out;
  const Constraints& c = study.constraints;
  if (c.ride_height) {
    const RideHeight& r = *c.ride_height;
    out.push_back("ride_height: rear wheel radius - front wheel radius = " +
                  format_value(r.rear_radius_minus_front_radius_in) + " in, within " +
                  (r.within_round_off() ? std::string("round-off (1e-9 in)")
                                        : format_value(r.tolerance_in) + " in"));
  }
  if (c.wheel_speed_match) {
    const WheelSpeedMatch& w = *c.wheel_speed_match;
    out.push_back(w.max_mismatch_percent
                      ? "wheel_speed_match: |K_front - K_rear| / K_front <= " +
                            format_value(*w.max_mismatch_percent) + " %"
                      : "wheel_speed_match: |K_front - K_rear| <= " +
                            format_value(*w.max_k_sys_difference_m_per_rad) + " m/rad");
  }
  if (c.belts) {
    if (c.belts->front) out.push_back("belt: front " + describe_belt(*c.belts->front));
    if (c.belts->rear) out.push_back("belt: rear " + describe_belt(*c.belts->rear));
  }
  if (c.weight) {
    out.push_back("weight: " + format_value(c.weight->base_lb) +
                  " lb base + the chosen parts <= " + format_value(c.weight->max_lb) + " lb");
  }
  for (const MetricLimit& l : c.limits) out.push_back("limit: " + limit_name(l));
  return out;
}

std::string limit_name(const MetricLimit& l) {
  const std::string metric(to_string(l.metric));
  std::string name;
  if (l.min && l.max) {
    name = format_value(*l.min) + " <= " + metric + " <= " + format_value(*l.max);
  } else if (l.min) {
    name = metric + " >= " + format_value(*l.min);
  } else {
    name = metric + " <= " + format_value(*l.max);
  }
  if (l.probability) name += " with probability " + format_value(*l.probability);
  return name;
}

std::string describe_simulation(const Study& study) {
  const SimulationSettings& s = study.simulation;
  std::string out =
      s.model == DriveModel::physical ? "physical model (docs/physical-model.md), " : "";
  out += s.method == Method::exact ? std::string("exact closed-form solution")
                                   : "Euler integration, dt " + format_value(s.time_step_s) + " s";
  return out + ", " + format_value(s.total_time_s) + " s simulated";
}

}  // namespace drivesweep
