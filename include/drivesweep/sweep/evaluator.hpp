#pragma once
// Judges one design against a study: the geometric constraints first (no motion computed for a
// design that fails them), then the metrics, the metric limits and whether the objective is
// reached. Pure and const: threads share one Evaluator.

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The first constraint a design fails, in the order of product.md's counts.
enum class Verdict : std::size_t { feasible, ride_height, wheel_speed_match, limits, unreachable };
inline constexpr std::size_t kVerdictCount = 5;
[[nodiscard]] std::string_view to_string(Verdict v) noexcept;

struct Evaluation {
  Verdict verdict = Verdict::feasible;
  Metrics metrics;       // filled unless a geometric constraint failed
  double objective = 0;  // the objective metric's value (feasible designs)
};

// The relative width by which a lookup window (a binary search on a sorted table) is widened so
// that round-off in its bounds (a few ulps) never drops a value the exact check accepts; every
// value found in it is checked exactly.
inline constexpr double kLookupWindowSlack = 1e-9;

class Evaluator {
 public:
  explicit Evaluator(const Study& study) noexcept;  // refers to the study: keep it alive

  [[nodiscard]] Evaluation evaluate(const Design& d) const noexcept;
  // out[i] = evaluate(designs[i]) for up to kBatchLanes designs that met the geometric
  // constraints (designs.size() == out.size()): their metrics computed by compute_metrics_batch.
  void judge_batch(std::span<const Design> designs, std::span<Evaluation> out) const noexcept;
  // The geometric constraints alone: feasible, ride_height or wheel_speed_match.
  [[nodiscard]] Verdict geometric_verdict(const Design& d) const noexcept;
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
  // Every K_rear * scale for which some K_rear meets the wheel-speed match with k_front lies in
  // [lo, hi], widened by kLookupWindowSlack (so the caller's scale may carry round-off of its
  // own); [0, +inf] without a wheel-speed constraint. Precondition: scale > 0.
  struct Window {
    double lo, hi;
  };
  [[nodiscard]] Window k_rear_window(double k_front, double scale) const noexcept;
  // Whether the limits or the objective read a rear-axle metric (K_rear or the mismatch): if
  // not, designs that differ only in their rear belt get the same verdict and rank key.
  [[nodiscard]] bool reads_rear_axle_metrics() const noexcept { return reads_rear_axle_; }
  [[nodiscard]] bool meets_limits(const Metrics& m) const noexcept;
  // The index in study.constraints.limits of the first limit m fails; limits.size() if none.
  [[nodiscard]] std::size_t first_failing_limit(const Metrics& m) const noexcept;
  // The verdict of a design that met the geometric constraints, from its metrics: limits, then
  // whether the objective was reached. Sets `objective` to the objective metric's value.
  [[nodiscard]] Verdict judge(const Metrics& m, double& objective) const noexcept;
  // Smaller is better: the objective value, negated when maximising, rounded to 40 bits of
  // mantissa (about 12 significant digits). Designs that differ only by round-off (the same
  // K_sys reached through other parts) then tie, and the tie goes to grid order on any build.
  // Precondition: objective is finite.
  [[nodiscard]] double rank_key(double objective) const noexcept;

 private:
  const Study& study_;
  Metric objective_metric_ = Metric::time_to_distance_s;
  bool maximize_ = false;
  double ride_height_tolerance_in_ = 0;  // RideHeight::applied_tolerance_in(), once
  bool reads_rear_axle_ = false;
  const WheelSpeedMatch* wheel_speed_match_ = nullptr;  // into study_, or none
};

}  // namespace drivesweep
