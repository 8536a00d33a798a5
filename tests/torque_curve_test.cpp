// Tests of TorqueSpeedCurve and clamped_motor_curve against the spec's clamp,
// tau = min(max(tau_0 (1 - omega/omega_NL), 0), tau_limit) (eqs. 74-75), written out here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "drivesweep/model/torque_curve.hpp"

namespace drivesweep {
namespace {

// Default design's tau_0, omega_NL and tau_limit to 4 digits; any positive values would do.
constexpr double kTau0 = 0.4365;
constexpr double kOmegaNl = 2766.0;
constexpr double kTauLimit = 0.1672;

double spec_clamp(double omega, double tau0, double w_nl, double tau_limit) {
  return std::min(std::max(tau0 * (1.0 - omega / w_nl), 0.0), tau_limit);
}

// a + b omega and tau_0 (1 - omega/omega_NL) are equal algebraically but round differently: they
// agree to a few ulps of tau_0.
constexpr double kTorqueTol = 1e-14 * kTau0;

TEST(ClampedMotorCurve, TractionLimitedMotorHasFlatThenFallingSegment) {
  const TorqueSpeedCurve c = clamped_motor_curve(kTau0, kOmegaNl, kTauLimit);
  ASSERT_EQ(c.size(), 2u);
  const double knee = kOmegaNl * (1.0 - kTauLimit / kTau0);  // tau_0 (1 - w/w_NL) = tau_limit
  EXPECT_EQ(c[0].omega_start_rad_s, 0.0);
  EXPECT_NEAR(c[0].omega_end_rad_s, knee, 1e-12 * kOmegaNl);
  EXPECT_EQ(c[0].slope_nm_s_per_rad, 0.0);
  EXPECT_EQ(c[0].torque_at_zero_nm, kTauLimit);
  EXPECT_EQ(c[1].omega_start_rad_s, c[0].omega_end_rad_s);  // contiguous
  EXPECT_EQ(c[1].omega_end_rad_s, kOmegaNl);
  EXPECT_EQ(c[1].torque_at_zero_nm, kTau0);
  EXPECT_NEAR(c[1].slope_nm_s_per_rad, -kTau0 / kOmegaNl, 1e-14 * kTau0 / kOmegaNl);  // eq. (35)
}

TEST(ClampedMotorCurve, TorqueMatchesSpecClampAtManySpeeds) {
  const TorqueSpeedCurve c = clamped_motor_curve(kTau0, kOmegaNl, kTauLimit);
  // 0 to 1.2 omega_NL: the flat part, the knee, the falling line and beyond no-load.
  for (int i = 0; i <= 1200; ++i) {
    const double omega = kOmegaNl * i / 1000.0;
    EXPECT_NEAR(c.torque_at(omega), spec_clamp(omega, kTau0, kOmegaNl, kTauLimit), kTorqueTol)
        << "omega = " << omega;
  }
}

TEST(ClampedMotorCurve, TorqueIsContinuousAtTheKneeAndZeroAtNoLoad) {
  const TorqueSpeedCurve c = clamped_motor_curve(kTau0, kOmegaNl, kTauLimit);
  const double knee = c[0].omega_end_rad_s;
  EXPECT_NEAR(c.torque_at(std::nextafter(knee, 0.0)), kTauLimit, kTorqueTol);
  EXPECT_NEAR(c.torque_at(knee), kTauLimit, kTorqueTol);
  EXPECT_NEAR(c.torque_at(std::nextafter(kOmegaNl, 0.0)), 0.0, kTorqueTol);
  EXPECT_EQ(c.torque_at(kOmegaNl), 0.0);
  EXPECT_EQ(c.torque_at(2.0 * kOmegaNl), 0.0);
}

TEST(ClampedMotorCurve, StallBelowTractionLimitGivesOneFallingSegment) {
  const double tau_limit = 0.6;  // > tau_0: never traction-limited
  const TorqueSpeedCurve c = clamped_motor_curve(kTau0, kOmegaNl, tau_limit);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].omega_start_rad_s, 0.0);
  EXPECT_EQ(c[0].omega_end_rad_s, kOmegaNl);
  EXPECT_EQ(c[0].torque_at_zero_nm, kTau0);
  EXPECT_LT(c[0].slope_nm_s_per_rad, 0.0);
  for (int i = 0; i <= 1100; ++i) {
    const double omega = kOmegaNl * i / 1000.0;
    EXPECT_NEAR(c.torque_at(omega), spec_clamp(omega, kTau0, kOmegaNl, tau_limit), kTorqueTol)
        << "omega = " << omega;
  }
}

TEST(ClampedMotorCurve, StallEqualToTractionLimitGivesOneSegment) {
  const TorqueSpeedCurve c = clamped_motor_curve(kTau0, kOmegaNl, kTau0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].torque_at_zero_nm, kTau0);
  EXPECT_EQ(c.torque_at(0.0), kTau0);
}

TEST(ClampedMotorCurve, NoStallTorqueOrNoTractionGivesNoTorque) {
  const TorqueSpeedCurve no_current = clamped_motor_curve(0.0, kOmegaNl, kTauLimit);
  EXPECT_EQ(no_current.size(), 0u);
  EXPECT_EQ(no_current.torque_at(0.0), 0.0);
  EXPECT_EQ(no_current.torque_at(100.0), 0.0);
  const TorqueSpeedCurve no_traction = clamped_motor_curve(kTau0, kOmegaNl, 0.0);
  EXPECT_EQ(no_traction.size(), 0u);
  EXPECT_EQ(no_traction.torque_at(0.0), 0.0);
}

TEST(TorqueSpeedCurve, AppendedSegmentsAreContiguousAndZeroBeyondTheLast) {
  TorqueSpeedCurve c;
  c.append(100.0, 2.0, 0.0);    // flat 2 N m on [0, 100)
  c.append(300.0, 3.0, -0.01);  // 3 - 0.01 w on [100, 300): 2 at 100, 0 at 300
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].omega_start_rad_s, 0.0);
  EXPECT_EQ(c[0].omega_end_rad_s, 100.0);
  EXPECT_EQ(c[1].omega_start_rad_s, 100.0);
  EXPECT_EQ(c[1].omega_end_rad_s, 300.0);
  EXPECT_EQ(c.torque_at(0.0), 2.0);
  EXPECT_EQ(c.torque_at(99.0), 2.0);
  EXPECT_DOUBLE_EQ(c.torque_at(100.0), 2.0);
  EXPECT_DOUBLE_EQ(c.torque_at(200.0), 1.0);
  EXPECT_EQ(c.torque_at(300.0), 0.0);
  EXPECT_EQ(c.torque_at(1000.0), 0.0);
  EXPECT_DOUBLE_EQ(c[1].torque_at(250.0), 0.5);
}

TEST(TorqueSpeedCurve, HoldsUpToMaxSegments) {
  TorqueSpeedCurve c;
  for (std::size_t i = 0; i < TorqueSpeedCurve::kMaxSegments; ++i) {
    c.append(10.0 * static_cast<double>(i + 1), 1.0, 0.0);
  }
  EXPECT_EQ(c.size(), TorqueSpeedCurve::kMaxSegments);
  EXPECT_EQ(c.torque_at(55.0), 1.0);
  EXPECT_EQ(c.torque_at(60.0), 0.0);
}

}  // namespace
}  // namespace drivesweep
