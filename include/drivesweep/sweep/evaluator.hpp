#pragma once
// Judges one design against a study: the geometric constraints first (no motion computed for a
// design that fails them), then the metrics, the metric limits and whether the objective is
// reached. Pure and const: threads share one Evaluator.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/belt_fit.hpp"
#include "drivesweep/sweep/rank_key.hpp"
#include "drivesweep/sweep/secondary_objective.hpp"
#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

// The belts a design's two axles take under a study's belts constraint; an axle the constraint
// leaves free, or a study without one, takes a belt that always fits (NaN metrics).
struct BeltFits {
  BeltFit front{.fits = true};
  BeltFit rear{.fits = true};
};

// The relative width by which a lookup window (a binary search on a sorted table) is widened so
// that round-off in its bounds (a few ulps) never drops a value the exact check accepts; every
// value found in it is checked exactly.
inline constexpr double kLookupWindowSlack = 1e-9;

class Evaluator {
 public:
  explicit Evaluator(const Study& study) noexcept;  // refers to the study: keep it alive

  [[nodiscard]] Evaluation evaluate(const Design& d) const noexcept;
  // evaluate, with the metrics computed even when a geometric constraint fails (a baseline's).
  [[nodiscard]] Evaluation evaluate_with_metrics(const Design& d) const noexcept;
  // out[i] = evaluate(designs[i]) for up to kBatchLanes designs that met the geometric
  // constraints (designs.size() == out.size()): their metrics computed by compute_metrics_batch.
  void judge_batch(std::span<const Design> designs, std::span<Evaluation> out) const noexcept;
  // judge_batch with each design's belts as geometric_verdict fitted them (belts[i] those of
  // designs[i]), so that no belt is fitted twice.
  void judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                   std::span<Evaluation> out) const noexcept;
  // The metrics of designs that met every constraint checked before the metrics, kBatchLanes at
  // a time (judge_batch's).
  [[nodiscard]] std::vector<Metrics> metrics_of(std::span<const Design> designs) const;
  // The geometric constraints alone: feasible, ride_height, wheel_speed_match, belt or weight.
  [[nodiscard]] Verdict geometric_verdict(const Design& d) const noexcept {
    BeltFits unused;
    return geometric_verdict(d, unused);
  }
  // geometric_verdict, keeping in `belts` the fits its belt check made: both of a design that
  // passes it (as fit_belts gives them), whose metrics may then take them. (Inline, so that a
  // design rejected before the belts costs no more than its first checks.)
  [[nodiscard]] Verdict geometric_verdict(const Design& d, BeltFits& belts) const noexcept {
    return first_failed_before_metrics([&]<Verdict v>(std::integral_constant<Verdict, v>) {
      if constexpr (v == Verdict::ride_height) return meets_ride_height(d);
      if constexpr (v == Verdict::wheel_speed_match) return meets_wheel_speed_match(d);
      if constexpr (v == Verdict::belt) return fits_belts(d, belts);
      if constexpr (v == Verdict::weight) return meets_weight(d);
    });
  }
  // geometric_verdict, with both axles' belt metrics set in m whatever the verdict (for metrics
  // shown also when the geometry fails); each belt is fitted once.
  [[nodiscard]] Verdict geometric_verdict_with_belt_metrics(const Design& d,
                                                            Metrics& m) const noexcept;
  [[nodiscard]] bool meets_ride_height(const Design& d) const noexcept;
  [[nodiscard]] bool meets_wheel_speed_match(const Design& d) const noexcept;
  // The same check on the two axles' K_sys, as axle_k_sys_m_per_rad gives them.
  [[nodiscard]] bool meets_wheel_speed_match(double k_front, double k_rear) const noexcept {
    if (!wheel_speed_match_) return true;
    if (wheel_speed_match_->max_k_sys_difference_m_per_rad) {
      return std::fabs(k_front - k_rear) <= *wheel_speed_match_->max_k_sys_difference_m_per_rad;
    }
    return wheel_speed_mismatch_percent(k_front, k_rear) <=
           *wheel_speed_match_->max_mismatch_percent;
  }
  // Whether the study has a belts constraint, and the belt each axle's pulleys take under it
  // (its fits is true for an axle the constraint leaves free).
  [[nodiscard]] bool has_belts() const noexcept { return belts_ != nullptr; }
  [[nodiscard]] BeltFit front_belt(const Design& d) const noexcept {
    return belt_fit(front_belt_, d.front_pulley_teeth, d.front_motor_pulley_teeth);
  }
  [[nodiscard]] BeltFit rear_belt(const Design& d) const noexcept {
    return belt_fit(rear_belt_, d.rear_pulley_teeth, d.rear_motor_pulley_teeth);
  }
  [[nodiscard]] bool meets_belts(const Design& d) const noexcept {
    return belts_ == nullptr || (front_belt(d).fits && rear_belt(d).fits);
  }
  // Whether the study has a weight budget, and whether d's total_weight_lb is within it.
  [[nodiscard]] bool has_weight() const noexcept { return weight_ != nullptr; }
  [[nodiscard]] bool meets_weight(const Design& d) const noexcept {
    return weight_ == nullptr || d.total_weight_lb <= weight_->max_lb;
  }
  // Both axles' belts of design d.
  [[nodiscard]] BeltFits fit_belts(const Design& d) const noexcept {
    return {front_belt(d), rear_belt(d)};
  }
  // Sets both axles' belt metrics of design d in m (when the study has belts).
  void set_belt_metrics(const Design& d, Metrics& m) const noexcept {
    if (belts_ != nullptr) set_belt_metrics(fit_belts(d), m);
  }
  // Sets both axles' belt metrics from their fits in m (when the study has belts).
  void set_belt_metrics(const BeltFits& belts, Metrics& m) const noexcept {
    if (belts_ == nullptr) return;
    set_front_belt_metrics(belts.front, m);
    set_rear_belt_metrics(belts.rear, m);
  }
  // The belt metrics of an axle's fit (NaN where the study has no belt for it).
  static void set_front_belt_metrics(const BeltFit& fit, Metrics& m) noexcept {
    m[Metric::front_belt_teeth] = fit.teeth;
    m[Metric::front_belt_center_error_in] = fit.center_error_in;
  }
  static void set_rear_belt_metrics(const BeltFit& fit, Metrics& m) noexcept {
    m[Metric::rear_belt_teeth] = fit.teeth;
    m[Metric::rear_belt_center_error_in] = fit.center_error_in;
  }
  // Every K_rear * scale for which some K_rear meets the wheel-speed match with k_front lies in
  // [lo, hi], widened by kLookupWindowSlack (so the caller's scale may carry round-off of its
  // own); [0, +inf] without a wheel-speed constraint. Precondition: scale > 0.
  struct Window {
    double lo, hi;
  };
  [[nodiscard]] Window k_rear_window(double k_front, double scale) const noexcept;
  // Whether the limits or the objective read a rear-axle metric (K_rear, the mismatch or a rear
  // belt's): if not, designs that differ only in their rear belt get the same verdict and rank
  // key.
  [[nodiscard]] bool reads_rear_axle_metrics() const noexcept { return reads_rear_axle_; }
  [[nodiscard]] bool meets_limits(const Metrics& m) const noexcept;
  // The index in study.constraints.limits of the first limit m fails; limits.size() if none.
  [[nodiscard]] std::size_t first_failing_limit(const Metrics& m) const noexcept;
  // The verdict of a design that met the geometric constraints, from its metrics: the first
  // limit it fails, in their order, passing over a limit on a match's metric when the match is
  // unreachable; then unreachable if such a limit was passed over or the objective
  // (m[objective_metric()]) was not reached.
  [[nodiscard]] Rejection judge(const Metrics& m) const noexcept;
  // Sets e's verdict, limit and objective from its metrics (judge's verdict).
  void set_judgement(Evaluation& e) const noexcept;
  [[nodiscard]] Metric objective_metric() const noexcept { return objective_metric_; }
  [[nodiscard]] const SecondaryObjective& secondary() const noexcept { return secondary_; }
  // Where a feasible design with metrics m ranks: objective_key, then secondary_key.
  [[nodiscard]] RankKey rank_key(const Metrics& m) const noexcept {
    return {objective_key(m[objective_metric_]), secondary_key(m[secondary_.metric])};
  }
  // The study's objective_key (rank_key.hpp) of an objective value.
  [[nodiscard]] double objective_key(double objective) const noexcept {
    return drivesweep::objective_key(objective, maximize_);
  }
  // Smaller is better: the secondary objective's value (negated when it is maximised) in units
  // of its resolution, rounded to a whole number (or to 40 bits without a resolution);
  // +infinity when it cannot be computed.
  [[nodiscard]] double secondary_key(double value) const noexcept {
    const double x = secondary_.maximize ? -value : value;
    if (std::isnan(x)) return std::numeric_limits<double>::infinity();
    if (secondary_.resolution > 0) return std::nearbyint(x / secondary_.resolution);
    return rounded_to_40_bits(x);
  }

 private:
  // Whether both of d's belts fit (the rear one fitted only when the front one does), the fits
  // made kept in `belts`.
  [[nodiscard]] bool fits_belts(const Design& d, BeltFits& belts) const noexcept {
    if (belts_ == nullptr) return true;
    belts.front = front_belt(d);
    if (!belts.front.fits) return false;
    belts.rear = rear_belt(d);
    return belts.rear.fits;
  }
  // The fit of the pulleys to `belt`; one that always fits (NaN metrics) without a belt.
  [[nodiscard]] static BeltFit belt_fit(const BeltDrive* belt, double pulley_teeth,
                                        double motor_pulley_teeth) noexcept {
    if (belt == nullptr) return {.fits = true};
    return fit_belt(*belt, pulley_teeth, motor_pulley_teeth);
  }

  const Study& study_;
  Metric objective_metric_ = Metric::time_to_distance_s;
  bool maximize_ = false;
  SecondaryObjective secondary_;
  double ride_height_tolerance_in_ = 0;  // RideHeight::applied_tolerance_in(), once
  bool reads_rear_axle_ = false;
  const WheelSpeedMatch* wheel_speed_match_ = nullptr;  // into study_, or none
  const Belts* belts_ = nullptr;                        // likewise
  const WeightBudget* weight_ = nullptr;                // likewise
  const BeltDrive* front_belt_ = nullptr;               // into belts_, or none
  const BeltDrive* rear_belt_ = nullptr;
};

}  // namespace drivesweep
