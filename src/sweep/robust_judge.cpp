#include "drivesweep/sweep/robust_judge.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics_batch.hpp"

namespace drivesweep {

double nearest_rank_percentile(std::vector<double>& values, double percentile) {
  // Value number ceil(NN / 100 * S) of the sorted values, counting from 1. NN * S is exact for
  // a whole NN (and S below 2^53 / 100), so the ceiling is that of the exact quotient.
  const double rank = std::ceil(percentile * static_cast<double>(values.size()) / 100.0);
  const auto k = static_cast<std::size_t>(std::max(rank, 1.0)) - 1;
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(std::min(k, values.size() - 1));
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

RobustJudge::RobustJudge(const Study& study, const Evaluator& evaluator,
                         const ScenarioSet& scenarios)
    : study_(study),
      evaluator_(evaluator),
      scenarios_(scenarios),
      statistic_(study.objective->statistic.value_or(RobustStatistic{})),
      maximize_(study.objective->maximize),
      held_(study.constraints.limits.size()),
      held_and_reached_(study.constraints.limits.size()) {}

void RobustJudge::run_scenarios(const Design& d, bool keep_values) {
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  const Metric objective = evaluator_.objective_metric();
  const double unreached = maximize_ ? -std::numeric_limits<double>::infinity()
                                     : std::numeric_limits<double>::infinity();
  std::ranges::fill(held_, 0);
  std::ranges::fill(held_and_reached_, 0);
  meeting_ = 0;
  sum_ = 0;
  min_ = std::numeric_limits<double>::infinity();
  max_ = -std::numeric_limits<double>::infinity();
  values_.clear();
  values_kept_ = keep_values;
  std::array<Design, kBatchLanes> designs;
  std::array<Metrics, kBatchLanes> metrics;
  const std::uint64_t count = scenarios_.size();
  for (std::uint64_t begin = 0; begin < count; begin += kBatchLanes) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchLanes, count - begin));
    for (std::size_t l = 0; l < n; ++l) {
      designs[l] = d;
      scenarios_.apply(begin + l, designs[l]);
    }
    compute_metrics_batch(std::span(designs).first(n), study_.simulation, study_.distance_m,
                          std::span(metrics).first(n));
    for (std::size_t l = 0; l < n; ++l) {
      Metrics& m = metrics[l];
      evaluator_.set_belt_metrics(designs[l], m);
      if (observer_) observer_(designs[l], m);
      const double raw = m[objective];
      const bool reached = std::isfinite(raw);
      bool meets_all = reached;
      for (std::size_t j = 0; j < limits.size(); ++j) {
        const bool holds = limits[j].met_by(m[limits[j].metric]);
        held_[j] += holds ? 1 : 0;
        held_and_reached_[j] += holds && reached ? 1 : 0;
        meets_all = meets_all && holds;
      }
      meeting_ += meets_all ? 1 : 0;
      const double value = reached ? raw : unreached;
      sum_ += value;
      min_ = std::min(min_, value);
      max_ = std::max(max_, value);
      if (keep_values) values_.push_back(value);
    }
  }
}

double RobustJudge::statistic(bool values_kept) {
  switch (statistic_.kind) {
    case RobustStatistic::Kind::worst:
      return maximize_ ? min_ : max_;
    case RobustStatistic::Kind::mean:
      return sum_ / static_cast<double>(scenarios_.size());
    case RobustStatistic::Kind::percentile:
      break;
  }
  return values_kept ? nearest_rank_percentile(values_, statistic_.percentile)
                     : std::numeric_limits<double>::quiet_NaN();
}

RobustOutcome RobustJudge::judge(const Design& d) {
  const bool keep = statistic_.kind == RobustStatistic::Kind::percentile;
  run_scenarios(d, keep);
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  const auto count = static_cast<double>(scenarios_.size());
  for (std::size_t j = 0; j < limits.size(); ++j) {
    const bool passes = limits[j].probability ? static_cast<double>(held_and_reached_[j]) / count >=
                                                    *limits[j].probability
                                              : held_[j] == scenarios_.size();
    if (!passes) return {{Verdict::limits, j}, 0};
  }
  const double s = statistic(keep);
  if (!std::isfinite(s)) return {{Verdict::unreachable, 0}, 0};
  return {{Verdict::feasible, 0}, s};
}

RankKey RobustJudge::rank_key(const Design& d, const RobustOutcome& outcome) const noexcept {
  static_assert(kSecondaryObjective.metric == Metric::wheel_speed_mismatch_percent);
  const double mismatch = wheel_speed_mismatch_percent(
      axle_k_sys_m_per_rad(d.front_wheel_diameter_in, d.gearbox_reduction, d.front_pulley_teeth,
                           d.front_motor_pulley_teeth),
      axle_k_sys_m_per_rad(d.rear_wheel_diameter_in, d.gearbox_reduction, d.rear_pulley_teeth,
                           d.rear_motor_pulley_teeth));
  return {evaluator_.objective_key(outcome.statistic), Evaluator::secondary_key(mismatch)};
}

double RobustJudge::last_statistic() { return statistic(values_kept_); }

RobustSpread RobustJudge::spread(const Design& d) {
  run_scenarios(d, true);
  RobustSpread s;
  s.min = min_;
  s.max = max_;
  s.mean = sum_ / static_cast<double>(scenarios_.size());
  s.share_meeting = static_cast<double>(meeting_) / static_cast<double>(scenarios_.size());
  s.statistic = statistic(true);
  s.p10 = nearest_rank_percentile(values_, 10);
  s.p90 = nearest_rank_percentile(values_, 90);
  return s;
}

}  // namespace drivesweep
