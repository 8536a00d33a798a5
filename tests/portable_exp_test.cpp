// Tests of portable_exp against the C library's exp, the independent computation here: within
// 1 ulp over the whole range, and the IEEE special cases.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "drivesweep/model/detail/portable_exp.hpp"

namespace drivesweep {
namespace {

// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulps_apart(double a, double b) {
  const auto ia = std::bit_cast<std::int64_t>(a);
  const auto ib = std::bit_cast<std::int64_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

void expect_within_one_ulp(double lo, double hi, int samples) {
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> uniform(lo, hi);
  for (int i = 0; i < samples; ++i) {
    const double x = uniform(random);
    ASSERT_LE(ulps_apart(portable_exp(x), std::exp(x)), 1) << "x = " << x;
  }
}

TEST(PortableExp, WithinOneUlpNearZero) { expect_within_one_ulp(-0.5, 0.5, 200'000); }
TEST(PortableExp, WithinOneUlpOnTheMotionsArguments) { expect_within_one_ulp(-40, 0, 200'000); }
TEST(PortableExp, WithinOneUlpOverTheNormalRange) { expect_within_one_ulp(-708, 709, 200'000); }
TEST(PortableExp, WithinOneUlpIntoTheSubnormals) { expect_within_one_ulp(-745, -708, 200'000); }

TEST(PortableExp, ExactAtZero) {
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(-0.0), 1.0);
  EXPECT_EQ(portable_exp(1e-300), 1.0);
}

TEST(PortableExp, UnderflowsToZeroAndOverflowsToInfinity) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(portable_exp(-745.2), 0.0);
  EXPECT_EQ(portable_exp(-1e300), 0.0);
  EXPECT_EQ(portable_exp(-kInf), 0.0);
  EXPECT_EQ(portable_exp(709.79), kInf);
  EXPECT_EQ(portable_exp(1e300), kInf);
  EXPECT_EQ(portable_exp(kInf), kInf);
  // The smallest subnormal, e^-745.13 = 4.94e-324.
  EXPECT_EQ(portable_exp(-745.13), std::numeric_limits<double>::denorm_min());
}

TEST(PortableExp, NaNStaysNaN) {
  EXPECT_TRUE(std::isnan(portable_exp(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(portable_exp(-std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace drivesweep
