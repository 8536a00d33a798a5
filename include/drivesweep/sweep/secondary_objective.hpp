#pragma once
// The secondary objective: what breaks a tie on the objective before grid order does
// (docs/study-format.md, "Objective").

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// Any metric may serve; drivesweep's is the smaller wheel-speed mismatch, the better-synced
// design whose two belts fight least, compared to 1e-9 % (below which a mismatch is round-off,
// as the tables show it).
struct SecondaryObjective {
  Metric metric = Metric::wheel_speed_mismatch_percent;
  bool maximize = false;
  // Values closer than this tie, in the metric's unit; 0: rounded as the objective's key is.
  double resolution = 1e-9;
};
inline constexpr SecondaryObjective kSecondaryObjective{};
// The study's secondary objective: its objective's "then" (any metric, compared as the objective
// is, to about 12 significant digits), else kSecondaryObjective.
[[nodiscard]] SecondaryObjective secondary_objective(const Study& study) noexcept;

}  // namespace drivesweep
