#pragma once
// Every per-design metric of docs/study-format.md, computed from a design in one pure call.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// Enumerators equal their JSON names.
enum class Metric : std::size_t {
  k_sys_front_m_per_rad,
  k_sys_rear_m_per_rad,
  wheel_speed_mismatch_percent,
  top_speed_mph,
  stall_torque_nm,
  traction_limit_torque_nm,
  traction_ratio,
  traction_limited_at_stall,
  pushing_force_robot_n,
  max_accel_g,
  traction_limited_time_s,
  traction_current_limit_a,
  time_to_distance_s,
  speed_at_end_mph,
  front_normal_load_n,
  rear_normal_load_n,
  // The physical model's, over the sprint (docs/physical-model.md, "Metrics"); else NaN.
  peak_battery_current_a,
  min_battery_voltage_v,
  sprint_charge_mah,
  sprint_energy_j,
  sprint_motor_heat_j,
  sprint_temperature_rise_k,
  // The belts constraint's, set when a study has one (docs/study-format.md); NaN
  // otherwise.
  front_belt_teeth,
  rear_belt_teeth,
  front_belt_center_error_in,
  rear_belt_center_error_in,
  // The match model's push and pivot turn, for every physical design (docs/match-model.md), set
  // when the study asks for the match model's metrics; NaN otherwise.
  push_phase_current_a,
  push_battery_current_a,
  push_time_to_winding_limit_s,
  turn_force_ratio,
  pivot_turn_rate_deg_per_s,
  pivot_180_time_s,
  // The match model's, over the study's match; NaN without one or when the match is unreachable.
  match_peak_winding_temperature_c,
  match_end_winding_temperature_c,
  match_end_case_temperature_c,
  match_charge_mah,
  match_energy_j,
  match_battery_used_fraction,
  match_sprints,
  match_last_sprint_time_s,
  match_winding_limit_time_s,
};
inline constexpr std::size_t kMetricCount = 41;
// The metrics both models compute come first: Metric values below this.
inline constexpr std::size_t kSpecMetricCount = 16;
static_assert(static_cast<std::size_t>(Metric::peak_battery_current_a) == kSpecMetricCount);
// The belts constraint's metrics follow the physical model's: Metric values from this on, below
// kFirstMatchModelMetric.
inline constexpr std::size_t kFirstBeltMetric = 22;
static_assert(static_cast<std::size_t>(Metric::front_belt_teeth) == kFirstBeltMetric);
// The match model's metrics come last: Metric values from this on.
inline constexpr std::size_t kFirstMatchModelMetric = 26;
static_assert(static_cast<std::size_t>(Metric::push_phase_current_a) == kFirstMatchModelMetric);
// Of those, the ones over a match: Metric values from this on.
inline constexpr std::size_t kFirstMatchMetric = 32;
static_assert(static_cast<std::size_t>(Metric::match_peak_winding_temperature_c) ==
              kFirstMatchMetric);
static_assert(static_cast<std::size_t>(Metric::match_winding_limit_time_s) + 1 == kMetricCount);

// One row of the metric table: what `drivesweep list metrics`, the schema and the tables show.
// A metric is added with one row in metrics.cpp (and its enumerator above).
struct MetricInfo {
  Metric metric;
  std::string_view name;
  std::string_view label;        // short header with unit, for console tables
  bool is_boolean;               // 0 or 1: "yes" or "no" in words
  std::string_view unit;         // as in the name ("m/rad", "mph", "N m"); "" if dimensionless
  std::string_view description;  // one line: what it is, per side or for the robot
  // The one drive model that computes the metric; none: both do.
  std::optional<DriveModel> only_in_model = std::nullopt;
};

[[nodiscard]] std::span<const MetricInfo> metric_table() noexcept;
[[nodiscard]] const MetricInfo& info(Metric m) noexcept;
[[nodiscard]] std::optional<Metric> parse_metric(std::string_view name) noexcept;
[[nodiscard]] std::string_view to_string(Metric m) noexcept;
// Whether `model` computes the metric.
[[nodiscard]] bool computes(DriveModel model, Metric m) noexcept;
// Whether the belts constraint sets the metric (neither model computes it).
[[nodiscard]] constexpr bool is_belt_metric(Metric m) noexcept {
  return static_cast<std::size_t>(m) >= kFirstBeltMetric &&
         static_cast<std::size_t>(m) < kFirstMatchModelMetric;
}
// Whether the metric is the match model's: the push, the pivot turn or the match
// (metrics_match.hpp computes them).
[[nodiscard]] constexpr bool is_match_model_metric(Metric m) noexcept {
  return static_cast<std::size_t>(m) >= kFirstMatchModelMetric;
}
// Whether the metric is over the study's match (NaN when the match is unreachable).
[[nodiscard]] constexpr bool is_match_metric(Metric m) noexcept {
  return static_cast<std::size_t>(m) >= kFirstMatchMetric;
}

// Values indexed by Metric. A value that cannot be computed is NaN (normal loads without p and
// q, the physical model's metrics in the spec model, a match's metrics when the match is
// unreachable); time_to_distance_s is +infinity when the distance is not reached within
// total_time_s, and so are pivot_180_time_s when the robot cannot pivot and the times to the
// winding limit when the winding never reaches it. Booleans are 0 or 1.
struct Metrics {
  std::array<double, kMetricCount> values{};
  [[nodiscard]] double operator[](Metric m) const noexcept {
    return values[static_cast<std::size_t>(m)];
  }
  double& operator[](Metric m) noexcept { return values[static_cast<std::size_t>(m)]; }
};

// distance_m: the distance for time_to_distance_s (> 0), or nullopt for none (NaN then).
// The motion metrics use the given axle's K_sys; the spec's calculator uses the front.
// s.model chooses the drive model (the physical one: physical_metrics.hpp).
[[nodiscard]] Metrics compute_metrics(const Design& d, const SimulationSettings& s,
                                      std::optional<double> distance_m,
                                      Axle axle = Axle::front) noexcept;

// The metrics of the geometry alone, alike in both models: K_sys of both axles, their mismatch,
// and the normal loads (NaN without p and q).
void set_geometry_metrics(const Design& d, const DriveConstants& c, Metrics& m) noexcept;

}  // namespace drivesweep
