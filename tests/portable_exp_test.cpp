// Tests of portable_exp and portable_expm1 against the C library's exp and expm1, the independent
// computations here: within 1 ulp over their ranges, and the IEEE special cases.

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

// portable(x) within 1 ulp of library(x) at `samples` points drawn uniformly from [lo, hi].
template <class Portable, class Library>
void expect_within_one_ulp_of(Portable portable, Library library, double lo, double hi,
                              int samples) {
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<double> uniform(lo, hi);
  for (int i = 0; i < samples; ++i) {
    const double x = uniform(random);
    ASSERT_LE(ulps_apart(portable(x), library(x)), 1) << "x = " << x;
  }
}

void expect_within_one_ulp(double lo, double hi, int samples) {
  expect_within_one_ulp_of([](double x) { return portable_exp(x); },
                           [](double x) { return std::exp(x); }, lo, hi, samples);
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

void expect_expm1_within_one_ulp(double lo, double hi, int samples) {
  expect_within_one_ulp_of([](double x) { return portable_expm1(x); },
                           [](double x) { return std::expm1(x); }, lo, hi, samples);
}

TEST(PortableExpm1, WithinOneUlpNearZero) {
  expect_expm1_within_one_ulp(-1e-8, 0, 100'000);
  expect_expm1_within_one_ulp(-0.35, 0, 200'000);  // e^x = 2^0 e^r: the series alone
}
TEST(PortableExpm1, WithinOneUlpOnTheSprintsArguments) {
  expect_expm1_within_one_ulp(-40, 0, 200'000);
}
TEST(PortableExpm1, WithinOneUlpDownToMinusOne) { expect_expm1_within_one_ulp(-745, 0, 100'000); }

TEST(PortableExpm1, ExactAtZeroAndForTinyArguments) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(portable_expm1(0.0)), std::bit_cast<std::uint64_t>(0.0));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(portable_expm1(-0.0)), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(portable_expm1(-1e-300), -1e-300);
  EXPECT_EQ(portable_expm1(-1e-20), -1e-20);
}

TEST(PortableExpm1, ReachesMinusOneAndKeepsNaN) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(portable_expm1(-40.0), -1.0);
  EXPECT_EQ(portable_expm1(-1e300), -1.0);
  EXPECT_EQ(portable_expm1(-kInf), -1.0);
  EXPECT_TRUE(std::isnan(portable_expm1(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace drivesweep
