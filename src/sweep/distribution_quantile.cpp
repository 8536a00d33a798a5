#include "drivesweep/sweep/distribution_quantile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace drivesweep {
namespace {

// Acklam's coefficients: central region |p - 1/2| <= 1/2 - kTail, and the two tails.
constexpr std::array<double, 6> kA{-3.969683028665376e+01, 2.209460984245205e+02,
                                   -2.759285104469687e+02, 1.383577518672690e+02,
                                   -3.066479806614716e+01, 2.506628277459239e+00};
constexpr std::array<double, 5> kB{-5.447609879822406e+01, 1.615858368580409e+02,
                                   -1.556989798598866e+02, 6.680131188771972e+01,
                                   -1.328068155288572e+01};
constexpr std::array<double, 6> kC{-7.784894002430293e-03, -3.223964580411365e-01,
                                   -2.400758277161838e+00, -2.549732539343734e+00,
                                   4.374664141464968e+00,  2.938163982698783e+00};
constexpr std::array<double, 4> kD{7.784695709041462e-03, 3.224671290700398e-01,
                                   2.445134137142996e+00, 3.754408661907416e+00};
constexpr double kTail = 0.02425;

// The lower tail's approximation, at q = sqrt(-2 ln p).
double tail(double q) noexcept {
  return (((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
         ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1.0);
}

double acklam(double p) noexcept {
  if (p < kTail) return tail(std::sqrt(-2.0 * std::log(p)));
  if (p > 1.0 - kTail) return -tail(std::sqrt(-2.0 * std::log(1.0 - p)));
  const double q = p - 0.5;
  const double r = q * q;
  return (((((kA[0] * r + kA[1]) * r + kA[2]) * r + kA[3]) * r + kA[4]) * r + kA[5]) * q /
         (((((kB[0] * r + kB[1]) * r + kB[2]) * r + kB[3]) * r + kB[4]) * r + 1.0);
}

double triangular_quantile(const Distribution& t, double u) noexcept {
  const double width = t.to - t.from;
  const double rising = (t.mode - t.from) / width;  // F(mode)
  if (u < rising) return t.from + std::sqrt(u * width * (t.mode - t.from));
  return t.to - std::sqrt((1.0 - u) * width * (t.to - t.mode));
}

double truncated_normal_quantile(const Distribution& n, const ValueRange& bounds,
                                 double u) noexcept {
  const double low = standard_normal_cdf((bounds.min - n.mean) / n.sd);
  const double high = standard_normal_cdf((bounds.max - n.mean) / n.sd);
  const double p = low + u * (high - low);
  return n.mean + n.sd * standard_normal_quantile(p);
}

}  // namespace

double standard_normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

double standard_normal_quantile(double p) noexcept {
  if (!(p > 0.0)) return -INFINITY;
  if (!(p < 1.0)) return INFINITY;
  const double x = acklam(p);
  // One Halley step on Phi(x) - p = 0.
  const double e = standard_normal_cdf(x) - p;
  const double step = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(x * x / 2.0);
  return x - step / (1.0 + x * step / 2.0);
}

double distribution_quantile(const Distribution& dist, const ValueRange& bounds,
                             double u) noexcept {
  double x = 0.0;
  switch (dist.kind) {
    case DistributionKind::uniform:
      x = dist.from + u * (dist.to - dist.from);
      break;
    case DistributionKind::normal:
      x = truncated_normal_quantile(dist, bounds, u);
      break;
    case DistributionKind::triangular:
      x = triangular_quantile(dist, u);
      break;
  }
  return std::clamp(x, bounds.min, bounds.max);  // round-off at a truncation bound
}

}  // namespace drivesweep
