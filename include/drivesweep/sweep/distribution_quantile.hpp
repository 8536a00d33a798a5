#pragma once
// Inverse cumulative distribution functions: a draw u in (0, 1) (a Sobol coordinate or a
// pseudo-random number) becomes the value of an uncertain parameter.

#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/uncertainty.hpp"

namespace drivesweep {

// Phi(x), the standard normal distribution function.
[[nodiscard]] double standard_normal_cdf(double x) noexcept;
// Phi^-1(p) for p in (0, 1): P. J. Acklam's rational approximation refined by one Halley step
// on Phi (relative error near machine precision).
[[nodiscard]] double standard_normal_quantile(double p) noexcept;

// The value at cumulative probability u in (0, 1) of `dist`; a normal is truncated to
// `bounds` (the parameter's rule and hard bounds, so that every draw is a valid value).
[[nodiscard]] double distribution_quantile(const Distribution& dist, const ValueRange& bounds,
                                           double u) noexcept;

}  // namespace drivesweep
