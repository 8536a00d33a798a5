#include "drivesweep/model/metrics_match.hpp"

#include <cmath>
#include <limits>

#include "drivesweep/model/match.hpp"

namespace drivesweep {
namespace {

using M = Metric;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A time that is NaN although its inputs are given never comes: +infinity.
double never_is_infinite(double t_s, bool inputs_given) noexcept {
  return inputs_given && std::isnan(t_s) ? kInf : t_s;
}

void set_push_turn_metrics(const Design& d, const SimulationSettings& s, Metrics& m) noexcept {
  const PushTurnMetrics p = compute_push_turn_metrics(d, s);
  m[M::push_phase_current_a] = p.push_phase_current_a;
  m[M::push_battery_current_a] = p.push_battery_current_a;
  m[M::push_time_to_winding_limit_s] = never_is_infinite(
      p.push_time_to_winding_limit_s, d.has_thermal_network() && d.has_winding_limit());
  const bool footprint = d.has_footprint();
  m[M::turn_force_ratio] = footprint ? p.turn_force_ratio : kNaN;
  m[M::pivot_turn_rate_deg_per_s] = footprint ? p.pivot_turn_rate_deg_per_s : kNaN;
  m[M::pivot_180_time_s] = footprint ? p.pivot_180_time_s : kNaN;
}

void set_match_metrics(const Design& d, const SimulationSettings& s, Metrics& m) noexcept {
  for (std::size_t i = kFirstMatchMetric; i < kMetricCount; ++i) m.values[i] = kNaN;
  if (!s.match) return;
  const MatchOutcome o = run_match(d, s, *s.match);
  if (!o.reachable) return;
  m[M::match_peak_winding_temperature_c] = o.peak_winding_c;
  m[M::match_end_winding_temperature_c] = o.end_winding_c;
  m[M::match_end_case_temperature_c] = o.end_case_c;
  m[M::match_charge_mah] = o.charge_mah;
  m[M::match_energy_j] = o.energy_j;
  m[M::match_battery_used_fraction] = d.has_battery_capacity() ? o.battery_used_fraction : kNaN;
  m[M::match_sprints] = o.sprints;
  m[M::match_last_sprint_time_s] = o.last_sprint_time_s;
  m[M::match_winding_limit_time_s] =
      never_is_infinite(o.winding_limit_time_s, d.has_winding_limit());
}

}  // namespace

void set_match_model_metrics(const Design& d, const SimulationSettings& s, Metrics& m) noexcept {
  set_push_turn_metrics(d, s, m);
  set_match_metrics(d, s, m);
}

}  // namespace drivesweep
