#include "drivesweep/fit/bound_hits.hpp"

#include <cmath>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::vector<BoundHit> bound_hits(const FitProblem& problem, std::span<const double> x) {
  std::vector<BoundHit> out;
  for (std::size_t i = 0; i < problem.free().size(); ++i) {
    const ValueRange& b = problem.free()[i].bounds;
    const double tolerance = kAtBoundShare * (b.max - b.min);
    if (x[i] - b.min <= tolerance) {
      out.push_back({i, false, b.min});
    } else if (b.max - x[i] <= tolerance) {
      out.push_back({i, true, b.max});
    }
  }
  return out;
}

std::string describe_bound_hit(const FitProblem& problem, std::span<const double> x,
                               const BoundHit& hit) {
  return problem.name(hit.parameter) + " = " + format_significant(x[hit.parameter], 6) +
         " is at its " + (hit.upper ? "upper" : "lower") + " bound (" +
         format_significant(hit.bound, 6) + ")";
}

}  // namespace drivesweep
