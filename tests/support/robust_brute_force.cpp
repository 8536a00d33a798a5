#include "support/robust_brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "support/by_hand.hpp"

namespace drivesweep::test {

double nearest_rank(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto n = static_cast<double>(values.size());
  std::size_t rank = 1;
  while (static_cast<double>(rank) < p / 100.0 * n - 1e-9) ++rank;  // the smallest rank >= p n
  return values[rank - 1];
}

namespace {

std::vector<double> negated(std::vector<double> values) {
  for (double& v : values) v = -v;
  return values;
}

// The statistic of one metric's values across the scenarios (the worst there is where a
// scenario gives none), minimised or maximised.
double statistic_of(const RobustStatistic& statistic, const std::vector<double>& values,
                    bool maximize) {
  switch (statistic.kind) {
    case RobustStatistic::Kind::worst:
      return maximize ? *std::min_element(values.begin(), values.end())
                      : *std::max_element(values.begin(), values.end());
    case RobustStatistic::Kind::mean: {
      double sum = 0;
      for (const double v : values) sum += v;  // in scenario order, as the sweep adds them
      return sum / static_cast<double>(values.size());
    }
    case RobustStatistic::Kind::percentile:
      // Counted from the best: a maximised metric's values from the largest.
      return maximize ? -nearest_rank(negated(values), statistic.percentile)
                      : nearest_rank(values, statistic.percentile);
  }
  return 0;
}

}  // namespace

BruteResult robust_brute_force(const Study& study) {
  const std::optional<ThenObjective>& then = study.objective->then;
  const Grid grid(study);
  const Evaluator evaluator(study);
  const ScenarioSet scenarios(*study.uncertainty);
  const RobustStatistic statistic = *study.objective->statistic;
  const bool maximize = study.objective->maximize;
  const std::vector<MetricLimit>& limits = study.constraints.limits;
  BruteResult r;
  r.counts = counts_for(study);
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    Design d;
    grid.design_at(i, d);
    const Verdict geometric = evaluator.geometric_verdict(d);
    if (geometric != Verdict::feasible) {
      r.counts.reject({geometric, 0});
      continue;
    }
    std::vector<double> values, then_values;
    std::vector<std::uint64_t> held(limits.size()), held_reached(limits.size());
    std::uint64_t meeting = 0;
    for (std::uint64_t s = 0; s < scenarios.size(); ++s) {
      Design ds = d;
      scenarios.apply(s, ds);
      Metrics m = compute_metrics(ds, study.simulation, study.distance_m);
      evaluator.set_belt_metrics(ds, m);
      const double v = m[study.objective->metric];
      // A limit on a metric over a match that is unreachable (the match's charge is NaN then)
      // does not fail: the scenario is unreachable, like one that does not reach the objective.
      const bool match_unreachable = std::isnan(m[Metric::match_charge_mah]);
      auto reads_unreachable_match = [&](const MetricLimit& l) {
        return match_unreachable && to_string(l.metric).starts_with("match_");
      };
      const bool reached =
          std::isfinite(v) && std::none_of(limits.begin(), limits.end(), reads_unreachable_match);
      bool all = reached;
      for (std::size_t j = 0; j < limits.size(); ++j) {
        const double x = m[limits[j].metric];
        const bool holds = reads_unreachable_match(limits[j]) ||
                           (!std::isnan(x) && (!limits[j].min || x >= *limits[j].min) &&
                            (!limits[j].max || x <= *limits[j].max));
        held[j] += holds;
        held_reached[j] += holds && reached;
        all = all && holds;
      }
      meeting += all;
      const double inf = std::numeric_limits<double>::infinity();
      values.push_back(reached ? v : (maximize ? -inf : inf));
      if (then) {
        const double x = m[then->metric];
        then_values.push_back(reached && !std::isnan(x) ? x : (then->maximize ? -inf : inf));
      }
    }
    const auto n = static_cast<double>(values.size());
    std::optional<std::size_t> failed;
    for (std::size_t j = 0; j < limits.size() && !failed; ++j) {
      const bool ok = limits[j].probability
                          ? static_cast<double>(held_reached[j]) / n >= *limits[j].probability
                          : held[j] == values.size();
      if (!ok) failed = j;
    }
    if (failed) {
      r.counts.reject({Verdict::limits, *failed});
      continue;
    }
    double sum = 0;
    for (const double v : values) sum += v;  // in scenario order, as the sweep adds them
    RobustSpread spread;
    spread.min = *std::min_element(values.begin(), values.end());
    spread.max = *std::max_element(values.begin(), values.end());
    spread.mean = sum / n;
    spread.p10 = nearest_rank(values, 10);
    spread.p90 = nearest_rank(values, 90);
    spread.share_meeting = static_cast<double>(meeting) / n;
    spread.statistic = statistic_of(statistic, values, maximize);
    if (!std::isfinite(spread.statistic)) {
      r.counts.reject({Verdict::unreachable, 0});
      continue;
    }
    ++r.counts.feasible;
    const Metrics nominal = compute_metrics(d, study.simulation, study.distance_m);
    r.ranked.push_back({i, spread.statistic,
                        then ? statistic_of(statistic, then_values, then->maximize)
                             : nominal[Metric::wheel_speed_mismatch_percent],
                        spread});
  }
  r.counts.total = grid.size();
  // The project's ranking: the objective (rounded as the sweep rounds it), then the secondary
  // objective (the "then" metric's statistic rounded to 40 bits, negated when maximised; else
  // the nominal mismatch in units of 1e-9 %), then grid order.
  auto key = [&](const BruteDesign& b) {
    const double secondary =
        then ? (std::isnan(b.secondary)
                    ? std::numeric_limits<double>::infinity()
                    : rounded_to_40_bits(then->maximize ? -b.secondary : b.secondary))
             : std::nearbyint(b.secondary / 1e-9);
    return std::make_tuple(evaluator.objective_key(b.statistic), secondary, b.index);
  };
  std::sort(r.ranked.begin(), r.ranked.end(),
            [&](const BruteDesign& a, const BruteDesign& b) { return key(a) < key(b); });
  return r;
}

}  // namespace drivesweep::test
