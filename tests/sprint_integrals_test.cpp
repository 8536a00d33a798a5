// Tests of sprint_totals, the exact integrals of the pack current and the winding heat over a
// sprint (docs/physical-model.md, "Metrics"): against an adaptive quadrature in the test of the
// document's currents (tests/support/physical_by_hand) along the exact motion, on random designs
// through every kind of segment; the peak current against dense sampling; and the Euler method's
// sums converging to them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/sprint_integrals.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using test::near_rel;
using test::PhysicalByHand;

constexpr double kTEnd = 4.0;

struct ByQuadrature {
  double charge_c = 0;
  double heat_j = 0;
  double sampled_peak_a = 0;
};

// The integrals of M I_b and I_p^2 R_m over [0, t_end] along the motion's speed, by the test's
// own adaptive quadrature of the document's currents.
ByQuadrature by_quadrature(const PhysicalByHand& hand, const PhysicalMotion& motion, double t_end) {
  ByQuadrature q;
  const auto pack_current = [&](double t) {
    return hand.motors * hand.esc_current(motion.motor_speed_at(t));
  };
  const auto heat_rate = [&](double t) {
    const double i = hand.phase_current(motion.motor_speed_at(t));
    return i * i * hand.r_m;
  };
  q.charge_c = test::relative_integral(pack_current, 0.0, t_end, 1e-12);
  q.heat_j = test::relative_integral(heat_rate, 0.0, t_end, 1e-12);
  constexpr int kSamples = 20000;
  for (int i = 0; i <= kSamples; ++i) {
    q.sampled_peak_a = std::max(q.sampled_peak_a, pack_current(t_end * i / kSamples));
  }
  return q;
}

TEST(SprintIntegrals, MatchAdaptiveQuadratureOnRandomDesigns) {
  std::size_t battery_limited = 0;
  for (const Design& d : test::random_physical_designs(31, 30)) {
    const PhysicalByHand hand(d);
    const PhysicalCurve curve(physical_constants(d, Axle::front));
    const PhysicalMotion motion(curve);
    // The sprint to 60 % of the distance covered in kTEnd, or all of kTEnd for a standing robot.
    const double distance = 0.6 * motion.distance_at(kTEnd);
    const double t_end = distance > 0.0 ? motion.time_to_distance(distance) : kTEnd;
    const SprintTotals got = sprint_totals(motion, t_end);
    const ByQuadrature want = by_quadrature(hand, motion, t_end);
    SCOPED_TRACE("R_m " + std::to_string(d.motor_resistance_ohm) + ", R_b " +
                 std::to_string(d.battery_resistance_ohm) + ", B " +
                 std::to_string(d.esc_battery_current_limit_a));
    EXPECT_TRUE(near_rel(got.charge_c, want.charge_c, 1e-10));
    EXPECT_TRUE(near_rel(got.energy_j, hand.v_oc * want.charge_c, 1e-10));
    EXPECT_TRUE(near_rel(got.motor_heat_j, want.heat_j, 1e-10));
    // The sampled peak is below the exact one, and close to it.
    EXPECT_LE(want.sampled_peak_a, got.peak_pack_current_a * (1.0 + 1e-12));
    EXPECT_TRUE(near_rel(got.peak_pack_current_a, want.sampled_peak_a, 1e-3));
    EXPECT_TRUE(
        near_rel(got.min_pack_voltage_v, hand.v_oc - hand.r_b * got.peak_pack_current_a, 1e-13));
    for (std::size_t i = 0; i < motion.size(); ++i) {
      if (motion[i].kind == PhysicalMotion::Kind::battery_arc && motion[i].t_start_s < t_end) {
        ++battery_limited;
      }
    }
  }
  EXPECT_GE(battery_limited, 3u);
}

// A design whose phase limit is below its no-load current stands still drawing its current
// for the whole simulated time.
TEST(SprintIntegrals, AStandingDesignDrawsItsStallCurrentThroughout) {
  Design d;
  d.motor_resistance_ohm = 0.05;
  d.battery_resistance_ohm = 0.02;
  d.motor_no_load_current_a = 2.0;
  d.current_limit_a = 1.5;
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  ASSERT_FALSE(curve.moves());
  const PhysicalMotion motion(curve);
  const SprintTotals got = sprint_totals(motion, 5.0);
  // At rest E = 0: I_b (V - M R_b I_b) = I_p^2 R_m, the smaller root (in long double: the
  // quadratic formula cancels).
  const double c = 1.5 * 1.5 * 0.05;
  const long double a = 2.0L * 0.02L;
  const auto esc =
      static_cast<double>((22.2L - std::sqrt(22.2L * 22.2L - 4.0L * a * c)) / (2.0L * a));
  EXPECT_TRUE(near_rel(got.charge_c, 2.0 * esc * 5.0, 1e-13));
  EXPECT_TRUE(near_rel(got.motor_heat_j, c * 5.0, 1e-13));
  EXPECT_TRUE(near_rel(got.peak_pack_current_a, 2.0 * esc, 1e-13));
}

// The Euler method sums the same integrands step by step: its sums approach the exact integrals
// at first order in dt.
TEST(SprintIntegrals, EulerSumsConvergeToTheExactIntegrals) {
  for (const Design& d : test::random_physical_designs(41, 8)) {
    SimulationSettings exact;
    exact.model = DriveModel::physical;
    exact.total_time_s = kTEnd;
    const PhysicalCurve curve(physical_constants(d, Axle::front));
    const PhysicalMotion motion(curve);
    const double distance = 0.5 * motion.distance_at(kTEnd);
    const Metrics want = compute_metrics(d, exact, distance);
    for (Metric m : {Metric::sprint_charge_mah, Metric::sprint_motor_heat_j}) {
      double previous = 0.0;
      for (double dt : {1e-3, 5e-4, 2.5e-4}) {
        SimulationSettings euler = exact;
        euler.method = Method::euler;
        euler.time_step_s = dt;
        const double error = std::fabs(compute_metrics(d, euler, distance)[m] - want[m]);
        EXPECT_LT(error, 100.0 * dt * std::fabs(want[m]) + 1e-12) << to_string(m);
        if (previous > 1e-9 * std::fabs(want[m])) {
          EXPECT_GT(previous / error, 1.4) << to_string(m) << " dt " << dt;
          EXPECT_LT(previous / error, 2.8) << to_string(m) << " dt " << dt;
        }
        previous = error;
      }
    }
  }
}

}  // namespace
}  // namespace drivesweep
