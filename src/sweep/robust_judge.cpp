#include "drivesweep/sweep/robust_judge.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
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
                      keep_values, std::span(stats_).first(1));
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
    for (std::size_t l = 0; l < n; ++l) tally.add(0, columns_, l);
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
  return outcome(stats_[0]);
}

void RobustJudge::judge_batch(std::span<const Design> designs, std::span<RobustOutcome> out) {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  // Design by design unless the batch fills the lanes, the scenarios are tabled, no one needs a
  // scenario's Metrics and no "then" metric is tallied.
  if (designs.size() < kBatchLanes || (scenario_table_.empty() && !fields_.empty()) ||
      needs_scenario_metrics() || then_ != nullptr) {
    for (std::size_t l = 0; l < designs.size(); ++l) {
      out[l] = judge(designs[l]);
      if (interrupted_) return;
    }
    return;
  }
  ScenarioTally tally(study_.constraints.limits, evaluator_.objective_metric(), maximize_, then_,
                      statistic_.kind == RobustStatistic::Kind::percentile, stats_);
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
    for (std::size_t l = 0; l < kBatchLanes; ++l) tally.add(l, columns_, l);
  }
  tally.finish();
  for (std::size_t l = 0; l < kBatchLanes; ++l) out[l] = outcome(stats_[l]);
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

double RobustJudge::last_statistic() { return statistic(stats_[0]); }

RobustSpread RobustJudge::spread(const Design& d) {
  run_scenarios(d, true);
  ScenarioStats& stats = stats_[0];
  const auto count = static_cast<double>(scenarios_.size());
  RobustSpread s;
  s.min = stats.min;
  s.max = stats.max;
  s.mean = stats.sum / count;
  s.share_meeting = static_cast<double>(stats.meeting) / count;
  s.statistic = statistic(stats);
  s.p10 = nearest_rank_percentile(stats.values, 10);
  s.p90 = nearest_rank_percentile(stats.values, 90);
  return s;
}

}  // namespace drivesweep
