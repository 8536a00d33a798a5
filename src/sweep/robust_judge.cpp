#include "drivesweep/sweep/robust_judge.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/sweep/stop_request.hpp"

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

// The value a scenario that does not reach the objective counts as: the worst there is.
constexpr double unreached_value(bool maximize) {
  return maximize ? -std::numeric_limits<double>::infinity()
                  : std::numeric_limits<double>::infinity();
}

// Tallies one design's scenarios into its ScenarioStats, a batch of them (lanes of
// MetricColumns) at a time, in scenario order: the running values in members until finish().
class ScenarioTally {
 public:
  ScenarioTally(std::span<const MetricLimit> limits, Metric objective, bool maximize,
                const ThenObjective* then, bool keep_values, ScenarioStats& stats)
      : limits_(limits),
        objective_(static_cast<std::size_t>(objective)),
        unreached_(unreached_value(maximize)),
        then_(then),
        stats_(stats) {
    stats.held.assign(limits.size(), 0);
    stats.held_and_reached.assign(limits.size(), 0);
    stats.values.clear();
    stats.values_kept = keep_values;
    stats.secondary.values.clear();
  }

  // Lanes 0 to n - 1 of `columns`.
  void add(const MetricColumns& columns, std::size_t n) {
    const std::array<double, kBatchLanes>& objective = columns.values[objective_];
    std::array<bool, kBatchLanes> reached, meets_all;
    for (std::size_t l = 0; l < n; ++l) {
      reached[l] = std::isfinite(objective[l]);
      meets_all[l] = reached[l];
    }
    for (std::size_t j = 0; j < limits_.size(); ++j) {
      const std::array<double, kBatchLanes>& x =
          columns.values[static_cast<std::size_t>(limits_[j].metric)];
      std::uint64_t held = 0, held_and_reached = 0;
      for (std::size_t l = 0; l < n; ++l) {
        const bool holds = limits_[j].met_by(x[l]);
        held += holds ? 1u : 0u;
        held_and_reached += holds && reached[l] ? 1u : 0u;
        meets_all[l] = meets_all[l] && holds;
      }
      stats_.held[j] += held;
      stats_.held_and_reached[j] += held_and_reached;
    }
    for (std::size_t l = 0; l < n; ++l) {
      meeting_ += meets_all[l] ? 1u : 0u;
      const double value = reached[l] ? objective[l] : unreached_;
      sum_ += value;  // scenario by scenario: rounds as a plain loop's sum
      low_ = std::min(low_, value);
      high_ = std::max(high_, value);
      if (stats_.values_kept) stats_.values.push_back(value);
    }
    if (then_ != nullptr) add_secondary(columns, reached, n);
  }

  void finish() {
    stats_.meeting = meeting_;
    stats_.sum = sum_;
    stats_.min = low_;
    stats_.max = high_;
    stats_.secondary.sum = secondary_sum_;
    stats_.secondary.min = secondary_low_;
    stats_.secondary.max = secondary_high_;
  }

 private:
  // The "then" metric's values, the worst there is where the objective is not reached or the
  // metric cannot be computed.
  void add_secondary(const MetricColumns& columns, const std::array<bool, kBatchLanes>& reached,
                     std::size_t n) {
    const std::array<double, kBatchLanes>& x =
        columns.values[static_cast<std::size_t>(then_->metric)];
    const double worst = unreached_value(then_->maximize);
    for (std::size_t l = 0; l < n; ++l) {
      const double value = reached[l] && !std::isnan(x[l]) ? x[l] : worst;
      secondary_sum_ += value;
      secondary_low_ = std::min(secondary_low_, value);
      secondary_high_ = std::max(secondary_high_, value);
      if (stats_.values_kept) stats_.secondary.values.push_back(value);
    }
  }

  std::span<const MetricLimit> limits_;
  std::size_t objective_;
  double unreached_;
  const ThenObjective* then_;
  ScenarioStats& stats_;
  std::uint64_t meeting_ = 0;
  double sum_ = 0;
  double low_ = std::numeric_limits<double>::infinity();
  double high_ = -std::numeric_limits<double>::infinity();
  double secondary_sum_ = 0;
  double secondary_low_ = std::numeric_limits<double>::infinity();
  double secondary_high_ = -std::numeric_limits<double>::infinity();
};

// Two doubles side by side, and a comparison's result on them (all bits set where it holds):
// the width every x86-64 has (SSE2); GCC and Clang lower it to scalars elsewhere.
typedef double TwoDoubles __attribute__((vector_size(16)));
typedef std::int64_t TwoMasks __attribute__((vector_size(16)));
constexpr std::size_t kPairs = kBatchLanes / 2;

// The same for kBatchLanes designs side by side, lane l design l, one scenario at a time: each
// lane's running values, two lanes per vector, by ScenarioTally's formulas lane by lane
// (isfinite as x - x == 0, std::min and std::max as their comparisons; counts as integers).
class GroupTally {
 public:
  GroupTally(std::span<const MetricLimit> limits, Metric objective, bool maximize, bool keep_values,
             std::span<ScenarioStats, kBatchLanes> stats)
      : limits_(limits),
        objective_(static_cast<std::size_t>(objective)),
        unreached_(unreached_value(maximize)),
        keep_values_(keep_values),
        stats_(stats),
        held_(limits.size()),
        held_and_reached_(limits.size()) {
    for (const MetricLimit& limit : limits) {
      bounds_.push_back({static_cast<std::size_t>(limit.metric), limit.lower(), limit.upper()});
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    low_.fill(TwoDoubles{kInf, kInf});
    high_.fill(TwoDoubles{-kInf, -kInf});
    for (ScenarioStats& s : stats) {
      s.values.clear();
      s.values_kept = keep_values;
    }
  }

  // The scenario's metrics of the kBatchLanes designs.
  void add(const MetricColumns& columns) {
    const TwoDoubles unreached{unreached_, unreached_};
    for (std::size_t p = 0; p < kPairs; ++p) {
      const TwoDoubles objective = pair(columns, objective_, p);
      const TwoMasks reached = objective - objective == 0.0;
      TwoMasks meets_all = reached;
      for (std::size_t j = 0; j < bounds_.size(); ++j) {
        const TwoDoubles x = pair(columns, bounds_[j].metric, p);
        const TwoMasks at_least = x >= bounds_[j].lower;
        const TwoMasks at_most = x <= bounds_[j].upper;
        const TwoMasks holds = at_least & at_most;  // met_by
        held_[j][p] -= holds;                       // a mask is -1 where it holds
        held_and_reached_[j][p] -= holds & reached;
        meets_all &= holds;
      }
      meeting_[p] -= meets_all;
      const TwoDoubles value = reached ? objective : unreached;
      sum_[p] += value;
      low_[p] = value < low_[p] ? value : low_[p];     // std::min(low, value)
      high_[p] = high_[p] < value ? value : high_[p];  // std::max(high, value)
      if (keep_values_) {
        stats_[2 * p].values.push_back(value[0]);
        stats_[2 * p + 1].values.push_back(value[1]);
      }
    }
  }

  void finish() {
    for (std::size_t l = 0; l < kBatchLanes; ++l) {
      ScenarioStats& out = stats_[l];
      out.held.resize(limits_.size());
      out.held_and_reached.resize(limits_.size());
      for (std::size_t j = 0; j < limits_.size(); ++j) {
        out.held[j] = static_cast<std::uint64_t>(held_[j][l / 2][l % 2]);
        out.held_and_reached[j] = static_cast<std::uint64_t>(held_and_reached_[j][l / 2][l % 2]);
      }
      out.meeting = static_cast<std::uint64_t>(meeting_[l / 2][l % 2]);
      out.sum = sum_[l / 2][l % 2];
      out.min = low_[l / 2][l % 2];
      out.max = high_[l / 2][l % 2];
    }
  }

 private:
  using Counts = std::array<TwoMasks, kPairs>;

  // Lanes 2p and 2p + 1 of metric m's column.
  static TwoDoubles pair(const MetricColumns& columns, std::size_t m, std::size_t p) {
    TwoDoubles v;
    std::memcpy(&v, columns.values[m].data() + 2 * p, sizeof v);
    return v;
  }

  // A limit's metric and bounds (MetricLimit::lower and upper).
  struct Bounds {
    std::size_t metric;
    double lower, upper;
  };

  std::span<const MetricLimit> limits_;
  std::vector<Bounds> bounds_;
  std::size_t objective_;
  double unreached_;
  bool keep_values_;
  std::span<ScenarioStats, kBatchLanes> stats_;
  std::vector<Counts> held_, held_and_reached_;  // per limit
  Counts meeting_{};
  std::array<TwoDoubles, kPairs> sum_{}, low_, high_;
};

}  // namespace

RobustJudge::RobustJudge(const Study& study, const Evaluator& evaluator,
                         const ScenarioSet& scenarios)
    : study_(study),
      evaluator_(evaluator),
      scenarios_(scenarios),
      statistic_(study.objective->statistic.value_or(RobustStatistic{})),
      maximize_(study.objective->maximize),
      then_(study.objective->then ? &*study.objective->then : nullptr),
      reads_belts_(reads_belt_metric(study, evaluator.objective_metric()) ||
                   (then_ != nullptr && is_belt_metric(then_->metric))),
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
  interrupted_ = false;
  if (axes_) axes_->start();
  ScenarioTally tally(study_.constraints.limits, evaluator_.objective_metric(), maximize_, then_,
                      keep_values, stats_);
  const bool per_lane = needs_scenario_metrics();
  design_columns_.set_every_lane(d);
  const std::uint64_t count = scenarios_.size();
  for (std::uint64_t begin = 0; begin < count; begin += kBatchLanes) {
    if (stop_requested(stop_)) {
      interrupted_ = true;
      return;
    }
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBatchLanes, count - begin));
    const ScenarioLanes batch{&design_columns_, fields_, lane_values(begin), n};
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
  tally.finish();
}

void RobustJudge::stream_to(AxisStatistics& axes) noexcept {
  axes_ = &axes;
  // The Pareto metrics are read too: a belt metric among them needs the belts' metrics set.
  reads_belts_ =
      reads_belts_ || std::ranges::any_of(study_.report.pareto, [](const ParetoMetric& p) {
        return is_belt_metric(p.metric);
      });
}

double RobustJudge::statistic_of(double sum, double min, double max, std::vector<double>& values,
                                 bool values_kept, bool maximize) const {
  switch (statistic_.kind) {
    case RobustStatistic::Kind::worst:
      return maximize ? min : max;
    case RobustStatistic::Kind::mean:
      return sum / static_cast<double>(scenarios_.size());
    case RobustStatistic::Kind::percentile:
      break;
  }
  return values_kept ? nearest_rank_percentile(values, statistic_.percentile, maximize)
                     : std::numeric_limits<double>::quiet_NaN();
}

double RobustJudge::statistic(ScenarioStats& stats) const {
  return statistic_of(stats.sum, stats.min, stats.max, stats.values, stats.values_kept, maximize_);
}

RobustOutcome RobustJudge::outcome(ScenarioStats& stats) const {
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  const auto count = static_cast<double>(scenarios_.size());
  for (std::size_t j = 0; j < limits.size(); ++j) {
    const bool passes =
        limits[j].probability
            ? static_cast<double>(stats.held_and_reached[j]) / count >= *limits[j].probability
            : stats.held[j] == scenarios_.size();
    if (!passes) return {{Verdict::limits, j}, 0};
  }
  const double s = statistic(stats);
  if (!std::isfinite(s)) return {{Verdict::unreachable, 0}, 0};
  if (then_ == nullptr) return {{Verdict::feasible, 0}, s};
  ValueStats& t = stats.secondary;
  return {{Verdict::feasible, 0},
          s,
          statistic_of(t.sum, t.min, t.max, t.values, stats.values_kept, then_->maximize)};
}

RobustOutcome RobustJudge::judge(const Design& d) {
  run_scenarios(d, statistic_.kind == RobustStatistic::Kind::percentile);
  return outcome(stats_);
}

void RobustJudge::judge_group(std::span<const Design> designs, std::span<RobustOutcome> out) {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  // Design by design unless the group fills the lanes, the scenarios are tabled, no one needs a
  // scenario's Metrics and no "then" metric is tallied.
  if (designs.size() < kBatchLanes || (scenario_table_.empty() && !fields_.empty()) ||
      needs_scenario_metrics() || then_ != nullptr) {
    for (std::size_t l = 0; l < designs.size(); ++l) {
      out[l] = judge(designs[l]);
      if (interrupted_) return;
    }
    return;
  }
  GroupTally tally(study_.constraints.limits, evaluator_.objective_metric(), maximize_,
                   statistic_.kind == RobustStatistic::Kind::percentile, group_stats_);
  for (std::size_t l = 0; l < kBatchLanes; ++l) design_columns_.set_lane(l, designs[l]);
  const std::size_t parameters = fields_.size();
  interrupted_ = false;
  for (std::uint64_t i = 0; i < scenarios_.size(); ++i) {
    if (i % kBatchLanes == 0 && stop_requested(stop_)) {
      interrupted_ = true;
      return;
    }
    // Scenario i's values, in every lane.
    const std::span<const ScenarioLanes::LaneValues> tabled =
        lane_values(i / kBatchLanes * kBatchLanes);
    for (std::size_t j = 0; j < parameters; ++j) lane_values_[j].fill(tabled[j][i % kBatchLanes]);
    compute_scenario_metrics_batch({&design_columns_, fields_, lane_values_, kBatchLanes},
                                   study_.simulation, study_.distance_m, columns_);
    tally.add(columns_);
  }
  tally.finish();
  for (std::size_t l = 0; l < kBatchLanes; ++l) out[l] = outcome(group_stats_[l]);
}

RankKey RobustJudge::rank_key(const Design& d, const RobustOutcome& outcome) const noexcept {
  const double objective = evaluator_.objective_key(outcome.statistic);
  if (then_ != nullptr) return {objective, evaluator_.secondary_key(outcome.secondary)};
  static_assert(kSecondaryObjective.metric == Metric::wheel_speed_mismatch_percent);
  const double mismatch = wheel_speed_mismatch_percent(
      axle_k_sys_m_per_rad(d.front_wheel_diameter_in, d.gearbox_reduction, d.front_pulley_teeth,
                           d.front_motor_pulley_teeth),
      axle_k_sys_m_per_rad(d.rear_wheel_diameter_in, d.gearbox_reduction, d.rear_pulley_teeth,
                           d.rear_motor_pulley_teeth));
  return {objective, evaluator_.secondary_key(mismatch)};
}

double RobustJudge::last_statistic() { return statistic(stats_); }

RobustSpread RobustJudge::spread(const Design& d) {
  run_scenarios(d, true);
  RobustSpread s;
  s.min = stats_.min;
  s.max = stats_.max;
  s.mean = stats_.sum / static_cast<double>(scenarios_.size());
  s.share_meeting = static_cast<double>(stats_.meeting) / static_cast<double>(scenarios_.size());
  s.statistic = statistic(stats_);
  s.p10 = nearest_rank_percentile(stats_.values, 10);
  s.p90 = nearest_rank_percentile(stats_.values, 90);
  return s;
}

}  // namespace drivesweep
