#pragma once
// Where a feasible design ranks: by the study's objective, a tie on it by the secondary
// objective, a tie on both by grid order (the index kept beside the key). Smaller ranks first.

namespace drivesweep {

// x rounded to 40 significant bits (about 12 digits), half to even: the rank keys' resolution.
[[nodiscard]] double rounded_to_40_bits(double x) noexcept;

// Smaller is better: the objective value, negated when maximising, rounded to 40 bits of
// mantissa (about 12 significant digits). Designs that differ only by round-off (the same K_sys
// reached through other parts) then tie, and the tie goes to the secondary objective, then to
// grid order, on any build. Precondition: objective is finite.
[[nodiscard]] inline double objective_key(double objective, bool maximize) noexcept {
  return rounded_to_40_bits(maximize ? -objective : objective);
}

struct RankKey {
  double objective = 0;  // objective_key: the objective, negated when maximised, rounded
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
