// Tests of PhysicalCurve (docs/physical-model.md, "Equations"): its currents and torques against
// the document's equations written out in tests/support/physical_by_hand, its segments against the
// piece that is least at each speed, and the top speed where the net torque reaches 0.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;
using test::PhysicalByHand;

char kind_letter(SegmentKind k) {
  return k == SegmentKind::traction_limited ? 't'
         : k == SegmentKind::phase_limited  ? 'p'
         : k == SegmentKind::full_duty      ? 'f'
                                            : 'b';
}

// |got - want| within tol of the larger of |want| and `scale`.
::testing::AssertionResult near_scaled(double got, double want, double scale, double tol) {
  if (std::fabs(got - want) <= tol * std::max(std::fabs(want), scale)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "got " << got << ", want " << want;
}

TEST(PhysicalCurve, CurrentsAndTorquesAreTheDocumentsOnRandomDesigns) {
  for (const Design& d : test::random_physical_designs(3, 40)) {
    const PhysicalByHand hand(d);
    const PhysicalCurve curve(physical_constants(d, Axle::front));
    const double top = hand.v_oc / hand.kt;  // I_1 = 0 there
    for (int i = 0; i <= 50; ++i) {
      const double omega = top * i / 50.0;
      const double scale = hand.i_lim;
      EXPECT_TRUE(
          near_scaled(curve.available_current(omega), hand.available_current(omega), scale, 1e-13));
      EXPECT_TRUE(near_scaled(curve.phase_current(omega), hand.phase_current(omega), scale, 1e-13));
      EXPECT_TRUE(
          near_scaled(curve.drive_torque(omega), hand.drive_torque(omega), hand.tau_limit, 1e-13));
      EXPECT_TRUE(
          near_scaled(curve.net_torque(omega), hand.net_torque(omega), hand.tau_limit, 1e-13));
      const PackDraw draw = curve.pack_draw(omega);
      EXPECT_TRUE(near_scaled(draw.esc_current_a, hand.esc_current(omega), 1.0, 1e-9));
      EXPECT_TRUE(near_rel(draw.pack_current_a, hand.motors * draw.esc_current_a, 1e-15));
      EXPECT_TRUE(near_rel(draw.pack_voltage_v,
                           hand.v_oc - hand.motors * hand.r_b * draw.esc_current_a, 1e-15));
    }
  }
}

// The curve's segments against the least piece by hand: contiguous from rest, merged, each
// piece the least inside its segment (away from its ends by a part in 10^6), and the last one
// ending at the top speed, where the net torque reaches 0 from above.
void expect_segments_are_the_least_pieces(const Design& d) {
  const PhysicalByHand hand(d);
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  if (!curve.moves()) {
    EXPECT_LE(hand.net_torque(0.0), 0.0);
    EXPECT_EQ(curve.top_speed_rad_s(), 0.0);
    return;
  }
  double start = 0.0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const CurveSegment& s = curve[i];
    EXPECT_EQ(s.omega_start_rad_s, start);
    EXPECT_GT(s.omega_end_rad_s, s.omega_start_rad_s);
    EXPECT_EQ(s.ends_at_top_speed, i + 1 == curve.size());
    if (i > 0) {
      EXPECT_NE(s.kind, curve[i - 1].kind);  // neighbours of one kind are merged
    }
    const double width = s.omega_end_rad_s - s.omega_start_rad_s;
    for (double f : {1e-6, 0.25, 0.5, 0.75, 1.0 - 1e-6}) {
      EXPECT_EQ(kind_letter(s.kind), hand.piece_at(s.omega_start_rad_s + f * width))
          << "segment " << i << " at " << f;
    }
    start = s.omega_end_rad_s;
  }
  const double top = curve.top_speed_rad_s();
  EXPECT_EQ(curve[curve.size() - 1].omega_end_rad_s, top);
  EXPECT_TRUE(near_scaled(hand.net_torque(top), 0.0, hand.tau_limit, 1e-12));
  EXPECT_GT(hand.net_torque(top * (1.0 - 1e-6)), 0.0);
}

TEST(PhysicalCurve, EachSegmentIsTheLeastPieceThroughoutAndEndsAtTheTopSpeed) {
  for (const Design& d : test::random_physical_designs(5, 60)) {
    expect_segments_are_the_least_pieces(d);
  }
}

// A low battery-current limit binds while the phase limit is still below full duty: at 40 A,
// phase-limited from rest, battery-limited from where I_3 = 40 A, then full duty.
TEST(PhysicalCurve, ABatteryLimitThatBindsBeforeFullDuty) {
  Design d;
  d.front_wheel_diameter_in = 2.5;
  d.rear_wheel_diameter_in = 3.5;
  d.front_pulley_teeth = 16;
  d.current_limit_a = 40.0;
  d.motor_resistance_ohm = 0.035;
  d.motor_no_load_current_a = 1.8;
  d.battery_resistance_ohm = 0.015;
  d.esc_battery_current_limit_a = 30.0;
  expect_segments_are_the_least_pieces(d);
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[0].kind, SegmentKind::phase_limited);
  EXPECT_EQ(curve[1].kind, SegmentKind::battery_limited);
  EXPECT_EQ(curve[2].kind, SegmentKind::full_duty);
}

// I_T = tau_limit / (n eta k_t) + I_0: with that phase limit the stall torque is the traction
// limit; I_n = I_0 + tau_rr / (n eta k_t) balances the losses.
TEST(PhysicalCurve, TractionAndBalancingCurrentsByHand) {
  Design d;
  d.motor_resistance_ohm = 0.04;
  d.motor_no_load_current_a = 1.5;
  d.motors_per_side = 2;
  d.rolling_resistance_coefficient = 0.02;
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  const double m = 15.0 * kLb;
  const double k = 2.5 / 2.0 * kIn / (19.0 * 20.0 / 30.0);
  const double kt = 60.0 / (2.0 * kPi * 1400.0);
  EXPECT_TRUE(near_rel(curve.traction_current(), m * kG * k / (2.0 * 0.8 * kt) + 1.5, 1e-14));
  EXPECT_TRUE(
      near_rel(curve.balancing_current(), 0.02 * m * kG * k / (2.0 * 0.8 * kt) + 1.5, 1e-14));
  // Two motors: the ESC's phase limit of 80 A makes twice one motor's torque.
  EXPECT_TRUE(near_rel(curve.drive_torque(0.0), 2.0 * 0.8 * kt * (80.0 - 1.5), 1e-14));
  // The rotors count once per motor: I_eq = m K^2 + 2 I_rotor.
  d.rotor_inertia_kg_m2 = 3e-6;
  EXPECT_TRUE(
      near_rel(physical_constants(d, Axle::front).inertia_eq_kg_m2, m * k * k + 2.0 * 3e-6, 1e-14));
}

}  // namespace
}  // namespace drivesweep
