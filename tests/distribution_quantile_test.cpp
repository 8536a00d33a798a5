#include "drivesweep/sweep/distribution_quantile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace drivesweep {
namespace {

// Phi(x) written out here from the C library's erfc, not the code under test.
double phi(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

TEST(StandardNormalQuantile, KnownQuantiles) {
  EXPECT_EQ(standard_normal_quantile(0.5), 0.0);
  EXPECT_NEAR(standard_normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(standard_normal_quantile(0.9), 1.2815515655446004, 1e-14);
  EXPECT_NEAR(standard_normal_quantile(0.025), -1.959963984540054, 1e-14);
}

// Across both tails and the centre, Phi(quantile(p)) gives p back.
TEST(StandardNormalQuantile, InvertsPhiInEveryRegion) {
  for (double x = -8.0; x <= 2.0; x += 0.125) {  // above, p rounds near 1
    const double p = phi(x);
    EXPECT_NEAR(standard_normal_quantile(p), x, 1e-12 * std::max(1.0, std::fabs(x))) << "p = " << p;
  }
}

constexpr ValueRange kAnything{-1e9, 1e9};

TEST(DistributionQuantile, UniformIsLinear) {
  const Distribution d{.kind = DistributionKind::uniform, .from = 0.7, .to = 1.1};
  EXPECT_DOUBLE_EQ(distribution_quantile(d, kAnything, 0.25), 0.8);
  EXPECT_DOUBLE_EQ(distribution_quantile(d, kAnything, 0.5), 0.9);
}

// Triangular(0.7, 0.8, 0.9): F(x) = (x - 0.7)^2 / (0.2 * 0.1) below the mode, so F(0.75) =
// 0.0025 / 0.02 = 0.125; by symmetry F(0.85) = 0.875 and F(0.8) = 0.5.
TEST(DistributionQuantile, TriangularByHand) {
  const Distribution d{.kind = DistributionKind::triangular, .from = 0.7, .to = 0.9, .mode = 0.8};
  EXPECT_NEAR(distribution_quantile(d, kAnything, 0.125), 0.75, 1e-15);
  EXPECT_NEAR(distribution_quantile(d, kAnything, 0.5), 0.8, 1e-15);
  EXPECT_NEAR(distribution_quantile(d, kAnything, 0.875), 0.85, 1e-15);
}

// A normal truncated to the parameter's bounds: its distribution function is
// (Phi(z) - Phi(alpha)) / (Phi(beta) - Phi(alpha)), and every draw is inside the bounds.
TEST(DistributionQuantile, NormalIsTruncatedToTheBounds) {
  const Distribution d{.kind = DistributionKind::normal, .mean = 0.95, .sd = 0.1};
  const ValueRange efficiency{1e-3, 1.0};
  const double alpha = phi((efficiency.min - 0.95) / 0.1);
  const double beta = phi((efficiency.max - 0.95) / 0.1);
  for (const double u : {1e-9, 0.01, 0.3, 0.5, 0.9, 0.999999}) {
    const double x = distribution_quantile(d, efficiency, u);
    EXPECT_LE(x, 1.0);
    EXPECT_NEAR((phi((x - 0.95) / 0.1) - alpha) / (beta - alpha), u, 1e-12) << "u = " << u;
  }
  // Untruncated in effect where the bounds are far: the median is the mean.
  EXPECT_NEAR(distribution_quantile(d, kAnything, 0.5), 0.95, 1e-15);
}

}  // namespace
}  // namespace drivesweep
