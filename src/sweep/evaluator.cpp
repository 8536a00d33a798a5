#include "drivesweep/sweep/evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/study/belt_drive.hpp"

namespace drivesweep {
namespace {
bool is_rear_axle_metric(Metric m) noexcept {
  return m == Metric::k_sys_rear_m_per_rad || m == Metric::wheel_speed_mismatch_percent ||
         m == Metric::rear_belt_teeth || m == Metric::rear_belt_center_error_in;
}

// The first limit that m fails, or null. (A pointer, not an index: judge's loop then compiles to
// a walk over the limits with no size to compute.)
const MetricLimit* first_failing(const std::vector<MetricLimit>& limits,
                                 const Metrics& m) noexcept {
  for (const MetricLimit& limit : limits) {
    if (!limit.met_by(m[limit.metric])) return &limit;
  }
  return nullptr;
}
}  // namespace

Evaluator::Evaluator(const Study& study) noexcept : study_(study) {
  if (study.objective) {
    objective_metric_ = study.objective->metric;
    maximize_ = study.objective->maximize;
  }
  secondary_ = secondary_objective(study);
  if (study.constraints.ride_height) {
    ride_height_tolerance_in_ = study.constraints.ride_height->applied_tolerance_in();
  }
  if (study.constraints.wheel_speed_match)
    wheel_speed_match_ = &*study.constraints.wheel_speed_match;
  if (study.constraints.belts) {
    belts_ = &*study.constraints.belts;
    if (belts_->front) front_belt_ = &*belts_->front;
    if (belts_->rear) rear_belt_ = &*belts_->rear;
  }
  if (study.constraints.weight) weight_ = &*study.constraints.weight;
  // A rear belt's metric as the secondary objective is the design's own, not its group's.
  reads_rear_axle_ =
      (study.objective && is_rear_axle_metric(study.objective->metric)) ||
      (is_belt_metric(secondary_.metric) && !is_front_belt_metric(secondary_.metric));
  for (const MetricLimit& limit : study.constraints.limits) {
    reads_rear_axle_ = reads_rear_axle_ || is_rear_axle_metric(limit.metric);
  }
}

bool Evaluator::meets_ride_height(const Design& d) const noexcept {
  const std::optional<RideHeight>& ride_height = study_.constraints.ride_height;
  return !ride_height || ride_height->deviation_in(d) <= ride_height_tolerance_in_;
}

bool Evaluator::meets_wheel_speed_match(const Design& d) const noexcept {
  if (!study_.constraints.wheel_speed_match) return true;
  return meets_wheel_speed_match(
      axle_k_sys_m_per_rad(d.front_wheel_diameter_in, d.gearbox_reduction, d.front_pulley_teeth,
                           d.front_motor_pulley_teeth),
      axle_k_sys_m_per_rad(d.rear_wheel_diameter_in, d.gearbox_reduction, d.rear_pulley_teeth,
                           d.rear_motor_pulley_teeth));
}

Evaluator::Window Evaluator::k_rear_window(double k_front, double scale) const noexcept {
  if (!wheel_speed_match_) return {0.0, std::numeric_limits<double>::infinity()};
  const double tolerance = wheel_speed_match_->max_k_sys_difference_m_per_rad
                               ? *wheel_speed_match_->max_k_sys_difference_m_per_rad
                               : *wheel_speed_match_->max_mismatch_percent * 0.01 * k_front;
  return {std::max(0.0, (k_front - tolerance) * scale) * (1.0 - kLookupWindowSlack),
          (k_front + tolerance) * scale * (1.0 + kLookupWindowSlack)};
}

bool Evaluator::meets_limits(const Metrics& m) const noexcept {
  return first_failing(study_.constraints.limits, m) == nullptr;
}

std::size_t Evaluator::first_failing_limit(const Metrics& m) const noexcept {
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  const MetricLimit* failing = first_failing(limits, m);
  return failing ? static_cast<std::size_t>(failing - limits.data()) : limits.size();
}

Verdict Evaluator::geometric_verdict_with_belt_metrics(const Design& d, Metrics& m) const noexcept {
  BeltFits belts;
  const Verdict v = geometric_verdict(d, belts);
  // The fits the check did not reach: both before the belts, the rear after a front that failed.
  if (v == Verdict::ride_height || v == Verdict::wheel_speed_match) belts = fit_belts(d);
  if (v == Verdict::belt && !belts.front.fits) belts.rear = rear_belt(d);
  set_belt_metrics(belts, m);
  return v;
}

Evaluation Evaluator::evaluate(const Design& d) const noexcept {
  Evaluation e;
  BeltFits belts;
  e.verdict = geometric_verdict(d, belts);
  if (e.verdict != Verdict::feasible) return e;
  e.metrics = compute_metrics(d, study_.simulation, study_.distance_m);
  set_belt_metrics(belts, e.metrics);
  set_judgement(e);
  return e;
}

Evaluation Evaluator::evaluate_with_metrics(const Design& d) const noexcept {
  Evaluation e;
  e.metrics = compute_metrics(d, study_.simulation, study_.distance_m);
  e.verdict = geometric_verdict_with_belt_metrics(d, e.metrics);
  if (e.verdict == Verdict::feasible) set_judgement(e);
  return e;
}

void Evaluator::judge_batch(std::span<const Design> designs,
                            std::span<Evaluation> out) const noexcept {
  std::array<BeltFits, kBatchLanes> belts;
  if (belts_ != nullptr) {
    for (std::size_t l = 0; l < designs.size(); ++l) belts[l] = fit_belts(designs[l]);
  }
  judge_batch(designs, std::span(belts).first(designs.size()), out);
}

void Evaluator::judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                            std::span<Evaluation> out) const noexcept {
  std::array<Metrics, kBatchLanes> metrics;
  const std::span<Metrics> lanes = std::span(metrics).first(designs.size());
  compute_metrics_batch(designs, study_.simulation, study_.distance_m, lanes);
  for (std::size_t l = 0; l < designs.size(); ++l) {
    out[l].metrics = lanes[l];
    set_belt_metrics(belts[l], out[l].metrics);
    set_judgement(out[l]);
  }
}

std::vector<Metrics> Evaluator::metrics_of(std::span<const Design> designs) const {
  std::vector<Metrics> out(designs.size());
  std::array<Evaluation, kBatchLanes> evaluations;
  for (std::size_t begin = 0; begin < designs.size(); begin += kBatchLanes) {
    const std::size_t n = std::min(kBatchLanes, designs.size() - begin);
    judge_batch(designs.subspan(begin, n), std::span(evaluations).first(n));
    for (std::size_t l = 0; l < n; ++l) out[begin + l] = evaluations[l].metrics;
  }
  return out;
}

Rejection Evaluator::judge(const Metrics& m) const noexcept {
  const std::vector<MetricLimit>& limits = study_.constraints.limits;
  const MetricLimit* failing = first_failing(limits, m);
  if (failing == nullptr) {
    return {std::isfinite(m[objective_metric_]) ? Verdict::feasible : Verdict::unreachable, 0};
  }
  // A limit that reads an unreachable match has nothing to judge (its NaN fails it): it is
  // passed over, and the design counts as unreachable unless a later limit fails, as the judge
  // across the scenarios counts a scenario, whatever the limits' order.
  const double match_charge = m[Metric::match_charge_mah];
  for (; failing != limits.data() + limits.size(); ++failing) {
    if (!reads_unreachable_match(failing->metric, match_charge) &&
        !failing->met_by(m[failing->metric])) {
      return {Verdict::limits, static_cast<std::size_t>(failing - limits.data())};
    }
  }
  return {Verdict::unreachable, 0};
}

void Evaluator::set_judgement(Evaluation& e) const noexcept {
  const Rejection r = judge(e.metrics);
  e.verdict = r.verdict;
  e.limit = r.limit;
  e.objective = e.metrics[objective_metric_];
}

}  // namespace drivesweep
