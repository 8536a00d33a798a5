#pragma once
// The fitted values that ended at one of their bounds: the optimiser stopped there, pressed
// against the edge, not at an optimum of the logs, so such a fit is not to be trusted (a log in
// the wrong units, a design far from the robot, bounds too narrow).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/fit/fit_problem.hpp"

namespace drivesweep {

// A value within this share of its bounds' width from a bound is at that bound.
inline constexpr double kAtBoundShare = 1e-6;

struct BoundHit {
  std::size_t parameter = 0;  // the free parameter's index in x
  bool upper = false;         // at its upper bound, else its lower
  double bound = 0;
};

// The free parameters (not the time offsets) of x at a bound, in x's order.
[[nodiscard]] std::vector<BoundHit> bound_hits(const FitProblem& problem,
                                               std::span<const double> x);

// "friction_coefficient = 0.001 is at its lower bound (0.001)".
[[nodiscard]] std::string describe_bound_hit(const FitProblem& problem, std::span<const double> x,
                                             const BoundHit& hit);

}  // namespace drivesweep
