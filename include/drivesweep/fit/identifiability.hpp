#pragma once
// Warnings for a fitted parameter that the logs cannot pin down, each naming the test that
// would: the logs do not depend on it (its standard error is not determined, or exceeds its
// value), mu when the fitted robot is never traction-limited in the logged time, and two
// parameters whose correlation exceeds kCorrelationLimit.

#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_statistics.hpp"

namespace drivesweep {

inline constexpr double kCorrelationLimit = 0.99;

// The test that pins the parameter down, for the warnings and docs/fitting.md: "a launch ...".
[[nodiscard]] std::string_view separating_test(std::string_view parameter) noexcept;

[[nodiscard]] std::vector<std::string> identifiability_warnings(const FitProblem& problem,
                                                                std::span<const double> x,
                                                                const FitStatistics& stats);

}  // namespace drivesweep
