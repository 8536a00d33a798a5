#pragma once
// What a metric needs from a study beyond the design itself: the one rule every section that
// names a metric (objective, limits, Pareto front) checks.

#include <string>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/match_inputs.hpp"

namespace drivesweep {

// What the study gives that some metrics need.
struct MetricInputs {
  bool distance = false;           // /objective/distance_ft or distance_m, for time_to_distance_s
  bool centre_of_gravity = false;  // p and q, for the normal loads
  bool physical_model = false;     // "model": "physical", for its sprint metrics
  bool heat_capacity = false;      // motor_heat_capacity_j_per_k, for the temperature rise
  bool front_belt = false;         // /constraints/belts/front, for the front belt's metrics
  bool rear_belt = false;          // /constraints/belts/rear likewise
  MatchModelInputs match_model;    // the match, thermal, pack and footprint parameters
};

// The need of `m` that `given` leaves unmet, worded for a message ("time_to_distance_s needs
// /objective/distance_ft or /objective/distance_m"), or "" when every need is met.
[[nodiscard]] std::string unmet_need(Metric m, const MetricInputs& given);

}  // namespace drivesweep
