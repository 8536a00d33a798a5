#pragma once
// What a fit's optimum says about itself: the standard errors and correlations of x from the
// Jacobian J of the weighted residuals there (covariance s^2 (J^T J)^-1, s^2 = SSR / (n - p)),
// and each logged channel's RMSE and r^2.

#include <cstddef>
#include <span>
#include <vector>

#include "drivesweep/fit/fit_problem.hpp"

namespace drivesweep {

struct ChannelFit {
  std::size_t log = 0;
  std::size_t channel = 0;
  std::size_t samples = 0;
  double rmse = 0;       // in the logged unit
  double r_squared = 0;  // 1 - SS_res / SS_tot
  double weight = 0;     // what its residuals were divided by: its noise level, or its scale
};

struct FitStatistics {
  std::vector<double> standard_error;            // per entry of x; +infinity: not determined
  std::vector<std::vector<double>> correlation;  // NaN where an entry is not determined
  std::vector<double> sensitivity;               // the norm of each column of J
  // The cosine between two columns of J: near +-1, the logs see the two parameters move them
  // alike (defined where the correlation is not).
  std::vector<std::vector<double>> column_cosine;
  double residual_variance = 0;  // s^2
  std::vector<ChannelFit> channels;
};

// The Jacobian of the weighted residuals by central differences (one-sided at a bound), one
// column per entry of x.
[[nodiscard]] std::vector<std::vector<double>> residual_jacobian(const FitProblem& problem,
                                                                 std::span<const double> x);

[[nodiscard]] FitStatistics fit_statistics(const FitProblem& problem, std::span<const double> x);

// Chi-square's 99th percentile with k >= 1 degrees of freedom (Wilson-Hilferty): the rise of a
// fit's weighted sum of squares, over its residual variance, above which a change of k of its
// values makes it worse than the logs' noise explains (a likelihood-ratio test).
[[nodiscard]] double chi_square_99th_percentile(std::size_t k) noexcept;

// The inverse of a symmetric positive semi-definite matrix, by Gauss-Jordan elimination on its
// unit-diagonal scaling; a row and column whose pivot vanishes (a direction the data does not
// see) are +infinity on the diagonal and NaN elsewhere.
[[nodiscard]] std::vector<std::vector<double>> invert_normal_matrix(
    std::vector<std::vector<double>> a);

}  // namespace drivesweep
