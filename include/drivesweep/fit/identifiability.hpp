#pragma once
// Warnings for a fitted parameter that the logs cannot pin down, each naming the test that
// would: the logs do not depend on it (its standard error is not determined, or exceeds its
// value), mu when the fitted robot is never traction-limited in the logged time, and two
// parameters whose correlation exceeds kCorrelationLimit.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_statistics.hpp"

namespace drivesweep {

inline constexpr double kCorrelationLimit = 0.99;

// The test that pins the parameter down, for the warnings and docs/fitting.md: "a launch ...".
[[nodiscard]] std::string_view separating_test(std::string_view parameter) noexcept;

struct Identifiability {
  // The free parameters (indices in x) the logs do not pin down at all: a fitted value of
  // theirs says nothing about the robot (held at the design's, held_refit.hpp).
  std::vector<std::size_t> not_identifiable;
  std::vector<std::string> reasons;   // the warning of each of not_identifiable, in its order
  std::vector<std::string> warnings;  // these, the poorly identified and the alike pairs
};

[[nodiscard]] Identifiability check_identifiability(const FitProblem& problem,
                                                    std::span<const double> x,
                                                    const FitStatistics& stats);
// check_identifiability's warnings.
[[nodiscard]] std::vector<std::string> identifiability_warnings(const FitProblem& problem,
                                                                std::span<const double> x,
                                                                const FitStatistics& stats);

}  // namespace drivesweep
