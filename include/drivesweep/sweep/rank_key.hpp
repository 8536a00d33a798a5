#pragma once
// Where a feasible design ranks: by the study's objective, a tie on it by the secondary
// objective, a tie on both by grid order (the index kept beside the key). Smaller ranks first.

namespace drivesweep {

struct RankKey {
  double objective = 0;  // Evaluator::objective_key: the objective, negated when maximised, rounded
  double secondary = 0;  // Evaluator::secondary_key: the secondary objective, likewise

  constexpr RankKey() noexcept = default;
  // A key of the objective alone (secondary 0) converts from a double: ranking by one number.
  constexpr RankKey(double objective_key, double secondary_key = 0) noexcept  // NOLINT
      : objective(objective_key), secondary(secondary_key) {}

  friend constexpr bool operator<(const RankKey& a, const RankKey& b) noexcept {
    return a.objective < b.objective || (a.objective == b.objective && a.secondary < b.secondary);
  }
  friend constexpr bool operator==(const RankKey&, const RankKey&) noexcept = default;
};

}  // namespace drivesweep
