#pragma once
// A design's verdict: the first constraint it fails, in the one order every part of a run applies
// them (kConstraintOrder), and what a design judged at the nominal values carries to the outputs.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The first constraint a design fails (feasible: none).
enum class Verdict : std::size_t {
  feasible,
  ride_height,
  wheel_speed_match,
  belt,
  weight,
  limits,
  unreachable
};
inline constexpr std::size_t kVerdictCount = 7;
[[nodiscard]] std::string_view to_string(Verdict v) noexcept;

// The constraints in the order they are applied: a design is counted under the first it fails.
// The first four are checked on the design alone, before its motion is computed; the limits (in
// their listed order) and whether the objective is reached are checked on its metrics.
inline constexpr std::array<Verdict, kVerdictCount - 1> kConstraintOrder{
    Verdict::ride_height, Verdict::wheel_speed_match, Verdict::belt, Verdict::weight,
    Verdict::limits,      Verdict::unreachable};
// The constraints checked before the metrics: the first kConstraintsBeforeMetrics of the order.
inline constexpr std::size_t kConstraintsBeforeMetrics = 4;

// v's place in kConstraintOrder (kConstraintOrder.size() for feasible).
[[nodiscard]] constexpr std::size_t constraint_position(Verdict v) noexcept {
  for (std::size_t i = 0; i < kConstraintOrder.size(); ++i) {
    if (kConstraintOrder[i] == v) return i;
  }
  return kConstraintOrder.size();
}

// Whether v rejects a design before its metrics are computed (ride_height, wheel_speed_match,
// belt or weight).
[[nodiscard]] constexpr bool fails_before_metrics(Verdict v) noexcept {
  return constraint_position(v) < kConstraintsBeforeMetrics;
}
// Whether a limit on `metric` cannot judge the values it reads because the match they are over is
// unreachable (the match's metrics, match_charge_mah among them, are NaN then): what fails is the
// match's reachability, so the design (or the scenario) counts as unreachable, not as failing
// the limit.
[[nodiscard]] inline bool reads_unreachable_match(Metric metric, double match_charge_mah) noexcept {
  return is_match_metric(metric) && std::isnan(match_charge_mah);
}

// The first constraint checked before the metrics that a design fails (Verdict::feasible: none),
// asked in kConstraintOrder: meets(std::integral_constant<Verdict, v>{}) says whether it meets v.
// Unrolled at compile time, so that each check inlines as if written out in that order.
template <class Meets>
[[nodiscard]] constexpr Verdict first_failed_before_metrics(Meets&& meets) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    Verdict failed = Verdict::feasible;
    (void)((meets(std::integral_constant<Verdict, kConstraintOrder[I]>{}) ||
            (failed = kConstraintOrder[I], false)) &&
           ...);
    return failed;
  }
  (std::make_index_sequence<kConstraintsBeforeMetrics>{});
}

// The first constraint a design fails (Verdict::feasible: none), down to the limit: each entry
// of study.constraints.limits is counted under its own name.
struct Rejection {
  Verdict verdict = Verdict::feasible;
  std::size_t limit = 0;  // Verdict::limits: the index in study.constraints.limits
};

// The constraint's name in counts and messages: the verdict's ("ride_height"), a limit's own
// ("traction_ratio >= 1"). Precondition: a limit's index is one of study.constraints.limits.
[[nodiscard]] std::string rejection_name(const Study& study, const Rejection& r);

// A design judged at the nominal values.
struct Evaluation {
  Verdict verdict = Verdict::feasible;
  std::size_t limit = 0;  // Verdict::limits: the index of the first limit failed
  Metrics metrics;        // filled unless a constraint checked before the metrics failed
  double objective = 0;   // the objective metric's value (feasible designs)

  [[nodiscard]] Rejection rejection() const noexcept { return {verdict, limit}; }
};

}  // namespace drivesweep
