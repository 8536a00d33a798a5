#pragma once
// What a study gives that the match model's metrics need (docs/match-model.md, "Metrics"), and
// so which of them it computes and lists.

#include <string>
#include <string_view>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The thermal network's four parameters, in the order a message names the first one missing.
inline constexpr std::string_view kThermalNetworkParameters[] = {
    "motor_winding_to_case_k_per_w", "motor_case_to_ambient_k_per_w", "motor_heat_capacity_j_per_k",
    "motor_case_heat_capacity_j_per_k"};

struct MatchModelInputs {
  bool match = false;                // a "match" block
  std::string_view missing_thermal;  // the first thermal network parameter not given; "": none
  bool winding_limit = false;        // motor_max_winding_temperature_c
  bool battery_capacity = false;     // battery_capacity_mah
  bool footprint = false;            // wheelbase_in and track_width_in
  // Any parameter of the match model's own (the winding's heat capacity, older, aside).
  bool any_parameter = false;
};

// The study's: a parameter is given when the study sets it (an axis, a part) or its base value
// is given (is_not_given).
[[nodiscard]] MatchModelInputs match_model_inputs(const Study& study);

// One design's (simulate's): its given parameters and the settings' match.
[[nodiscard]] MatchModelInputs match_model_inputs(const Design& d, const SimulationSettings& s);

// The need of match-model metric m that `given` leaves unmet, worded for a message
// ("pivot_180_time_s needs wheelbase_in and track_width_in"); "" when met or m is no
// match-model metric.
[[nodiscard]] std::string unmet_match_model_need(Metric m, const MatchModelInputs& given);

// Whether a physical study computes the match model's metrics: it has a match, gives one of the
// match model's parameters, or names one of its metrics in a limit, the objective, its tie-break
// or a Pareto axis. Other studies cost and list nothing more.
[[nodiscard]] bool wants_match_model_metrics(const Study& study, const MatchModelInputs& given);

// The match-model metrics the study computes whose inputs it gives: those its result files list.
[[nodiscard]] bool lists_match_model_metric(const Study& study, Metric m);

}  // namespace drivesweep
