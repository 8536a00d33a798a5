#include "drivesweep/sweep/scenario_tally.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

ScenarioTally::ScenarioTally(std::span<const MetricLimit> limits, Metric objective, bool maximize,
                             const ThenObjective* then, bool keep_values,
                             std::span<ScenarioStats> stats)
    : limits_(limits),
      objective_(static_cast<std::size_t>(objective)),
      unreached_(unreached_value(maximize)),
      then_(then),
      stats_(stats) {
  for (ScenarioStats& s : stats) {
    s.held.assign(limits.size(), 0);
    s.held_and_reached.assign(limits.size(), 0);
    s.values.clear();
    s.values_kept = keep_values;
    s.secondary.values.clear();
  }
}

void ScenarioTally::add(std::size_t design, const MetricColumns& columns, std::size_t lane) {
  Running& r = running_[design];
  ScenarioStats& stats = stats_[design];
  const double objective = columns.values[objective_][lane];
  const double match_charge =
      columns.values[static_cast<std::size_t>(Metric::match_charge_mah)][lane];
  // A limit that reads an unreachable match makes the scenario unreachable (its objective the
  // worst there is), as it does a design at the nominal values, instead of failing itself.
  const bool reached =
      std::isfinite(objective) && std::ranges::none_of(limits_, [&](const MetricLimit& l) {
        return reads_unreachable_match(l.metric, match_charge);
      });
  bool meets_all = reached;
  for (std::size_t j = 0; j < limits_.size(); ++j) {
    const bool holds =
        reads_unreachable_match(limits_[j].metric, match_charge) ||
        limits_[j].met_by(columns.values[static_cast<std::size_t>(limits_[j].metric)][lane]);
    stats.held[j] += holds ? 1u : 0u;
    stats.held_and_reached[j] += holds && reached ? 1u : 0u;
    meets_all = meets_all && holds;
  }
  r.meeting += meets_all ? 1u : 0u;
  const double value = reached ? objective : unreached_;
  r.sum += value;  // scenario by scenario: rounds as a plain loop's sum
  r.low = std::min(r.low, value);
  r.high = std::max(r.high, value);
  if (stats.values_kept) stats.values.push_back(value);
  if (then_ != nullptr) add_secondary(r, stats, columns, lane, reached);
}

void ScenarioTally::add_secondary(Running& r, ScenarioStats& stats, const MetricColumns& columns,
                                  std::size_t lane, bool reached) {
  const double x = columns.values[static_cast<std::size_t>(then_->metric)][lane];
  const double value = reached && !std::isnan(x) ? x : unreached_value(then_->maximize);
  r.secondary_sum += value;
  r.secondary_low = std::min(r.secondary_low, value);
  r.secondary_high = std::max(r.secondary_high, value);
  if (stats.values_kept) stats.secondary.values.push_back(value);
}

void ScenarioTally::finish() noexcept {
  for (std::size_t s = 0; s < stats_.size(); ++s) {
    const Running& r = running_[s];
    ScenarioStats& out = stats_[s];
    out.meeting = r.meeting;
    out.sum = r.sum;
    out.min = r.low;
    out.max = r.high;
    out.secondary.sum = r.secondary_sum;
    out.secondary.min = r.secondary_low;
    out.secondary.max = r.secondary_high;
  }
}

}  // namespace drivesweep
