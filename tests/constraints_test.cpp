// Tests of the constraint rules beside their structs in study.hpp: the ride height's tolerance
// and deviation (spec Section 4), and a metric limit's check. Expected values are worked
// out by hand from the definitions, with wheel sizes whose halves and differences are exact.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drivesweep/model/design.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {
namespace {

Design wheels(double front_in, double rear_in) {
  Design d;
  d.front_wheel_diameter_in = front_in;
  d.rear_wheel_diameter_in = rear_in;
  return d;
}

TEST(Constraints, WheelRadiusDifferenceIsHalfTheDiameterDifference) {
  EXPECT_EQ(wheel_radius_difference_in(wheels(3.0, 3.75)), 0.375);  // (3.75 - 3) / 2
  EXPECT_EQ(wheel_radius_difference_in(wheels(3.5, 2.5)), -0.5);
  EXPECT_EQ(wheel_radius_difference_in(wheels(2.5, 3.5)), 0.5);  // Table 5: the 0.5 in offset
}

TEST(Constraints, RideHeightToleranceZeroAppliesTheRoundOff) {
  RideHeight exact;
  EXPECT_TRUE(exact.within_round_off());
  EXPECT_EQ(exact.applied_tolerance_in(), 1e-9);
  RideHeight tolerant;
  tolerant.tolerance_in = 0.01;
  EXPECT_FALSE(tolerant.within_round_off());
  EXPECT_EQ(tolerant.applied_tolerance_in(), 0.01);
}

TEST(Constraints, RideHeightDeviationIsTheDistanceFromTheOffset) {
  RideHeight r;
  r.rear_radius_minus_front_radius_in = 0.25;
  EXPECT_EQ(r.deviation_in(wheels(3.0, 3.75)), 0.125);  // radius difference 0.375
  EXPECT_EQ(r.deviation_in(wheels(3.0, 3.25)), 0.125);  // 0.125, on the other side
  EXPECT_EQ(r.deviation_in(wheels(3.0, 3.5)), 0.0);
  EXPECT_EQ(r.deviation_in(wheels(3.0, 2.0)), 0.75);  // -0.5
}

TEST(Constraints, MetricLimitBoundsAreInclusive) {
  MetricLimit at_least;
  at_least.min = 1.0;
  EXPECT_TRUE(at_least.met_by(1.0));
  EXPECT_TRUE(at_least.met_by(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(at_least.met_by(std::nextafter(1.0, 0.0)));
  MetricLimit at_most;
  at_most.max = 2.0;
  EXPECT_TRUE(at_most.met_by(2.0));
  EXPECT_TRUE(at_most.met_by(-1e300));
  EXPECT_FALSE(at_most.met_by(std::nextafter(2.0, 3.0)));
  MetricLimit between;
  between.min = 1.0;
  between.max = 2.0;
  EXPECT_TRUE(between.met_by(1.5));
  EXPECT_FALSE(between.met_by(0.5));
  EXPECT_FALSE(between.met_by(2.5));
}

TEST(Constraints, AMetricLimitIsNeverMetByNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MetricLimit at_least;
  at_least.min = 0.0;
  MetricLimit at_most;
  at_most.max = 0.0;
  EXPECT_FALSE(at_least.met_by(nan));
  EXPECT_FALSE(at_most.met_by(nan));
  EXPECT_FALSE(MetricLimit{}.met_by(nan));  // even with neither bound
  EXPECT_TRUE(MetricLimit{}.met_by(5.0));
}

}  // namespace
}  // namespace drivesweep
