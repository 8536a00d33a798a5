#pragma once
// The brute force of an uncertain study's grid sweep, written from the definitions
// (robust_judge.hpp): every design of the grid in turn, every scenario in turn, each through the
// plain one-design model (compute_metrics); the verdicts, statistics and spreads computed there.

#include <cstdint>
#include <vector>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep::test {

struct BruteDesign {
  std::uint64_t index = 0;
  double statistic = 0;
  // The "then" metric's statistic where the study names one; else the nominal design's
  // wheel-speed mismatch, as the plain sweep ranks.
  double secondary = 0;
  RobustSpread spread;
};

struct BruteResult {
  Counts counts;
  std::vector<BruteDesign> ranked;  // feasible designs, best first
};

// Value number ceil(p / 100 * n) of the sorted values, counting from 1.
[[nodiscard]] double nearest_rank(std::vector<double> values, double p);

// The study's counts and its feasible designs ranked as the project ranks them (the statistic,
// rounded as the sweep rounds it, then the "then" metric's statistic or the nominal mismatch,
// then grid order).
[[nodiscard]] BruteResult robust_brute_force(const Study& study);

}  // namespace drivesweep::test
