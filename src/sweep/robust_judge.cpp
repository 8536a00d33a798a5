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

// The most scenario values a judge tables (8 bytes each): past it they are drawn per batch.
constexpr std::uint64_t kMaxTabledValues = std::uint64_t{1} << 12;

bool reads_belt_metric(const Study& study, Metric objective) {
  return is_belt_metric(objective) ||
         std::ranges::any_of(study.constraints.limits,
                             [](const MetricLimit& l) { return is_belt_metric(l.metric); });
}

// A design's running statistics over its scenarios, a batch of scenarios' metrics at a time,
// kept in locals while a design runs.
class ScenarioTally {
 public:
  ScenarioTally(std::span<const MetricLimit> limits, Metric objective, bool maximize,
                std::uint64_t* held, std::uint64_t* held_and_reached,
                std::vector<double>* kept_values)
      : limits_(limits),
        objective_(objective),
        unreached_(maximize ? -std::numeric_limits<double>::infinity()
                            : std::numeric_limits<double>::infinity()),
        held_(held),
        held_and_reached_(held_and_reached),
        kept_values_(kept_values) {}

  // Lanes 0 to n - 1 of `columns`, in scenario order.
  void add(const MetricColumns& columns, std::size_t n) {
    const std::array<double, kBatchLanes>& objective = column(columns, objective_);
    unsigned reached = 0;  // bit l for lane l
    for (std::size_t l = 0; l < n; ++l) reached |= std::isfinite(objective[l]) ? 1u << l : 0u;
    unsigned meets_all = reached;
    for (std::size_t j = 0; j < limits_.size(); ++j) {
      const std::array<double, kBatchLanes>& x = column(columns, limits_[j].metric);
      unsigned holds = 0;
      for (std::size_t l = 0; l < n; ++l) holds |= limits_[j].met_by(x[l]) ? 1u << l : 0u;
      held_[j] += lanes_set(holds, n);
      held_and_reached_[j] += lanes_set(holds & reached, n);
      meets_all &= holds;
    }
    meeting += lanes_set(meets_all, n);
    for (std::size_t l = 0; l < n; ++l) {
      const double value = (reached >> l & 1u) != 0 ? objective[l] : unreached_;
      sum += value;  // scenario by scenario: rounds as a plain loop's sum
      low = std::min(low, value);
      high = std::max(high, value);
      if (kept_values_ != nullptr) kept_values_->push_back(value);
    }
  }

  std::uint64_t meeting = 0;
  double sum = 0;
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();

 private:
  // The count of bits set among bits 0 to n - 1 (a loop: the baseline x86-64 has no popcnt).
  static unsigned lanes_set(unsigned bits, std::size_t n) {
    unsigned count = 0;
    for (std::size_t l = 0; l < n; ++l) count += bits >> l & 1u;
    return count;
  }
  static const std::array<double, kBatchLanes>& column(const MetricColumns& columns, Metric m) {
    return columns.values[static_cast<std::size_t>(m)];
  }

  std::span<const MetricLimit> limits_;
  Metric objective_;
  double unreached_;
  std::uint64_t* held_;
  std::uint64_t* held_and_reached_;
  std::vector<double>* kept_values_;
};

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
      reads_belts_(reads_belt_metric(study, evaluator.objective_metric())),
      lane_values_(scenarios.parameter_count()) {
  const std::size_t parameters = scenarios.parameter_count();
  for (std::size_t j = 0; j < parameters; ++j) {
    fields_.push_back(design_field_index(scenarios.parameter(j).parameter->member));
  }
  if (scenarios.size() > kMaxTabledValues / std::max<std::size_t>(parameters, 1)) return;
  const std::uint64_t batches = (scenarios.size() + kBatchLanes - 1) / kBatchLanes;
  scenario_table_.resize(static_cast<std::size_t>(batches) * parameters);
  for (std::uint64_t b = 0; b < batches; ++b) {
    write_lane_values(b * kBatchLanes,
                      std::span(scenario_table_).subspan(b * parameters, parameters));
  }
}

void RobustJudge::write_lane_values(std::uint64_t begin,
                                    std::span<ScenarioLanes::LaneValues> out) const noexcept {
  std::array<double, kDesignFieldCount> values{};  // each uncertain parameter a field of Design
  const std::span<double> scenario = std::span(values).first(fields_.size());
  for (std::size_t l = 0; l < kBatchLanes; ++l) {
    scenarios_.values(std::min(begin + l, scenarios_.size() - 1), scenario);
    for (std::size_t j = 0; j < scenario.size(); ++j) out[j][l] = scenario[j];
  }
}

std::span<const ScenarioLanes::LaneValues> RobustJudge::lane_values(std::uint64_t begin) noexcept {
  const std::size_t parameters = fields_.size();
  if (scenario_table_.empty() && parameters > 0) {
    write_lane_values(begin, lane_values_);
    return lane_values_;
  }
  return std::span(scenario_table_).subspan(begin / kBatchLanes * parameters, parameters);
}

void RobustJudge::run_scenarios(const Design& d, bool keep_values) {
  std::ranges::fill(held_, 0);
  std::ranges::fill(held_and_reached_, 0);
  values_.clear();
  values_kept_ = keep_values;
  if (axes_) axes_->start();
  ScenarioTally tally(study_.constraints.limits, evaluator_.objective_metric(), maximize_,
                      held_.data(), held_and_reached_.data(), keep_values ? &values_ : nullptr);
  // Who needs each scenario as a design and its metrics, not only its columns' values.
  const bool per_lane = reads_belts_ || observer_ || axes_ != nullptr;
  const std::uint64_t count = scenarios_.size();
  for (std::uint64_t begin = 0; begin < count; begin += kBatchLanes) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchLanes, count - begin));
    const ScenarioLanes batch{&d, fields_, lane_values(begin), n};
    if (n == 1) {
      columns_.set_lane(0, compute_metrics(batch.design(0), study_.simulation, study_.distance_m));
    } else {
      compute_scenario_metrics_batch(batch, study_.simulation, study_.distance_m, columns_);
    }
    for (std::size_t l = 0; per_lane && l < n; ++l) {
      const Design lane = batch.design(l);
      Metrics m = columns_.lane(l);
      if (reads_belts_) {
        evaluator_.set_belt_metrics(lane, m);
        columns_.set_lane(l, m);
      }
      if (observer_) observer_(lane, m);
      if (axes_) axes_->add(m);
    }
    tally.add(columns_, n);
  }
  meeting_ = tally.meeting;
  sum_ = tally.sum;
  min_ = tally.low;
  max_ = tally.high;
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
