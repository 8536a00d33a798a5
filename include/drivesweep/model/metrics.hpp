#pragma once
// Every per-design metric named in product.md, computed from a design in one pure call.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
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
};
inline constexpr std::size_t kMetricCount = 16;

// One row of the metric table: what `drivesweep list metrics`, the schema and the tables show.
// A metric is added with one row in metrics.cpp (and its enumerator above).
struct MetricInfo {
  Metric metric;
  std::string_view name;
  std::string_view label;        // short header with unit, for console tables
  bool is_boolean;               // 0 or 1: "yes" or "no" in words
  std::string_view unit;         // as in the name ("m/rad", "mph", "N m"); "" if dimensionless
  std::string_view description;  // one line: what it is, per side or for the robot
};

[[nodiscard]] std::span<const MetricInfo> metric_table() noexcept;
[[nodiscard]] const MetricInfo& info(Metric m) noexcept;
[[nodiscard]] std::optional<Metric> parse_metric(std::string_view name) noexcept;
[[nodiscard]] std::string_view to_string(Metric m) noexcept;

// Values indexed by Metric. A value that cannot be computed is NaN (normal loads without p and
// q); time_to_distance_s is +infinity when the distance is not reached within total_time_s.
// Booleans are 0 or 1.
struct Metrics {
  std::array<double, kMetricCount> values{};
  [[nodiscard]] double operator[](Metric m) const noexcept {
    return values[static_cast<std::size_t>(m)];
  }
  double& operator[](Metric m) noexcept { return values[static_cast<std::size_t>(m)]; }
};

// distance_m: the distance for time_to_distance_s (> 0), or nullopt for none (NaN then).
// The motion metrics use the given axle's K_sys; the spec's calculator uses the front.
[[nodiscard]] Metrics compute_metrics(const Design& d, const SimulationSettings& s,
                                      std::optional<double> distance_m,
                                      Axle axle = Axle::front) noexcept;

}  // namespace drivesweep
