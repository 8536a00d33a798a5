#include "drivesweep/sweep/robust_judge.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"

namespace drivesweep {

double nearest_rank_percentile(std::vector<double>& values, double percentile, bool from_largest) {
  // Value number ceil(NN / 100 * S) of the sorted values, counting from 1. NN * S is exact for
  // a whole NN (and S below 2^53 / 100), so the ceiling is that of the exact quotient.
  const double rank = std::ceil(percentile * static_cast<double>(values.size()) / 100.0);
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(rank, 1.0)), values.size());
  const std::size_t at = from_largest ? values.size() - k : k - 1;  // 0-based, ascending
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(at);
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

namespace {

// The most scenario values a judge tables (8 bytes each): past it they are drawn per pair.
constexpr std::uint64_t kMaxTabledValues = std::uint64_t{1} << 12;

bool reads_belt_metric(const Study& study, Metric objective) {
  return is_belt_metric(objective) ||
         std::ranges::any_of(study.constraints.limits,
                             [](const MetricLimit& l) { return is_belt_metric(l.metric); });
}

}  // namespace

RobustJudge::RobustJudge(const Study& study, const Evaluator& evaluator,
                         const ScenarioSet& scenarios)
    : study_(study),
      evaluator_(evaluator),
      scenarios_(scenarios),
      statistic_(study.objective->statistic.value_or(RobustStatistic{})),
      maximize_(study.objective->maximize),
      held_(study.constraints.limits.size()),
      held_and_reached_(study.constraints.limits.size()),
      reads_belts_(reads_belt_metric(study, evaluator.objective_metric())) {
  const std::size_t parameters = scenarios.parameter_count();
  for (std::size_t j = 0; j < parameters; ++j) {
    members_.push_back(scenarios.parameter(j).parameter->member);
  }
  if (scenarios.size() > kMaxTabledValues / std::max<std::size_t>(parameters, 1)) return;
  scenario_values_.resize(static_cast<std::size_t>(scenarios.size()) * parameters);
  for (std::uint64_t i = 0; i < scenarios.size(); ++i) {
    scenarios.values(i, std::span(scenario_values_).subspan(i * parameters, parameters));
  }
}

void RobustJudge::write_scenario(std::uint64_t i, Design& lane) const noexcept {
  if (scenario_values_.empty()) {
    scenarios_.apply(i, lane);
    return;
  }
  const double* values = scenario_values_.data() + i * members_.size();
  for (std::size_t j = 0; j < members_.size(); ++j) lane.*members_[j] = values[j];
}

void RobustJudge::run_scenarios(const Design& d, bool keep_values) {
  const std::span<const MetricLimit> limits(study_.constraints.limits);
  const Metric objective = evaluator_.objective_metric();
  const double unreached = maximize_ ? -std::numeric_limits<double>::infinity()
                                     : std::numeric_limits<double>::infinity();
  std::ranges::fill(held_, 0);
  std::ranges::fill(held_and_reached_, 0);
  values_.clear();
  values_kept_ = keep_values;
  if (axes_) axes_->start();
  // Streamed in locals, scenario by scenario (the sum rounds as a plain loop's).
  std::uint64_t* const held = held_.data();
  std::uint64_t* const held_and_reached = held_and_reached_.data();
  std::uint64_t meeting = 0;
  double sum = 0;
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  const std::uint64_t count = scenarios_.size();
  // Every lane starts as d; a scenario then writes only the uncertain parameters' fields.
  const auto used = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchLanes, count));
  std::fill_n(lanes_.begin(), used, d);
  std::array<const Design*, kBatchLanes> lane_designs{};
  for (std::size_t l = 0; l < kBatchLanes; ++l) lane_designs[l] = &lanes_[l];
  for (std::uint64_t begin = 0; begin < count; begin += kBatchLanes) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchLanes, count - begin));
    for (std::size_t l = 0; l < n; ++l) write_scenario(begin + l, lanes_[l]);
    if (n == 1) {
      lane_metrics_[0] = compute_metrics(lanes_[0], study_.simulation, study_.distance_m);
    } else {
      compute_metrics_batch(std::span(lane_designs).first(n), study_.simulation, study_.distance_m,
                            std::span(lane_metrics_).first(n));
    }
    if (reads_belts_) {
      for (std::size_t l = 0; l < n; ++l) evaluator_.set_belt_metrics(lanes_[l], lane_metrics_[l]);
    }
    for (std::size_t l = 0; l < n; ++l) {
      const Metrics& m = lane_metrics_[l];
      if (observer_) observer_(lanes_[l], m);
      const double raw = m[objective];
      const bool reached = std::isfinite(raw);
      bool meets_all = reached;
      for (std::size_t j = 0; j < limits.size(); ++j) {
        const bool holds = limits[j].met_by(m[limits[j].metric]);
        held[j] += holds ? 1 : 0;
        held_and_reached[j] += holds && reached ? 1 : 0;
        meets_all = meets_all && holds;
      }
      meeting += meets_all ? 1 : 0;
      const double value = reached ? raw : unreached;
      sum += value;
      low = std::min(low, value);
      high = std::max(high, value);
      if (keep_values) values_.push_back(value);
      if (axes_) axes_->add(m);
    }
  }
  meeting_ = meeting;
  sum_ = sum;
  min_ = low;
  max_ = high;
}

void RobustJudge::stream_to(AxisStatistics& axes) noexcept {
  axes_ = &axes;
  // The Pareto metrics are read too: a belt metric among them needs the belts' metrics set.
  reads_belts_ =
      reads_belts_ || std::ranges::any_of(study_.report.pareto, [](const ParetoMetric& p) {
        return is_belt_metric(p.metric);
      });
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
  return values_kept ? nearest_rank_percentile(values_, statistic_.percentile, maximize_)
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
