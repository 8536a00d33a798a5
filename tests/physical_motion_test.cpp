// Tests of PhysicalMotion, the exact solution of I_eq dw/dt = tau_net(w) on the physical curve
// (docs/physical-model.md): against a plain RK4 integration of the document's equations written out
// in tests/support/physical_by_hand (no code of src/model), on random designs that pass through
// every kind of segment; the limit cases the document lists; monotonicity in the resistances and
// limits; and the Euler method's first-order convergence to the exact time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_metrics.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;
using test::PhysicalByHand;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTEnd = 4.0;
constexpr double kRk4Step = 2e-5;
constexpr double kCoarseStep = 1e-3;

// The design of physical-sweep.json's spec robot with its assumed motor and pack.
Design spec_robot() {
  Design d;
  d.speed_factor = 1.0;
  d.motor_resistance_ohm = 0.06;
  d.motor_no_load_current_a = 1.2;
  d.battery_resistance_ohm = 0.015;
  return d;
}

char kind_letter(SegmentKind k) {
  switch (k) {
    case SegmentKind::traction_limited:
      return 't';
    case SegmentKind::phase_limited:
      return 'p';
    case SegmentKind::full_duty:
      return 'f';
    case SegmentKind::battery_limited:
      return 'b';
  }
  return '?';
}

// The kinds of the motion's phases that start before t, in order.
std::string kinds_before(const PhysicalMotion& m, double t) {
  std::string s;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].kind == PhysicalMotion::Kind::hold || m[i].t_start_s >= t) break;
    s += kind_letter(m[i].segment);
  }
  return s;
}

// Random designs, a tenth of them made unable to move (a phase limit below the no-load current).
std::vector<Design> sprint_designs() {
  std::vector<Design> designs = test::random_physical_designs(13, 24);
  for (std::size_t i = 3; i < designs.size(); i += 10) {
    designs[i].motor_no_load_current_a = 3.0;
    designs[i].current_limit_a = 2.5;
  }
  return designs;
}

TEST(PhysicalMotion, MatchesRk4OnRandomDesignsThatCoverEverySegmentKind) {
  std::set<char> seen;
  std::size_t never_moving = 0;
  for (const Design& d : sprint_designs()) {
    const PhysicalByHand hand(d);
    const PhysicalCurve curve(physical_constants(d, Axle::front));
    const PhysicalMotion motion(curve);
    // The distance: 80 % of what a coarse RK4 covers in kTEnd (none for a design that stands
    // still); one fine RK4 run then gives the time to it and the speed and distance at kTEnd.
    const double coarse = test::rk4_sprint(hand, 0.0, kTEnd, kCoarseStep).distance_at_end_m;
    const double distance = 0.8 * coarse;
    const test::Rk4Sprint run = test::rk4_sprint(hand, distance, kTEnd, kRk4Step);
    SCOPED_TRACE("design with R_m " + std::to_string(d.motor_resistance_ohm) + ", B " +
                 std::to_string(d.esc_battery_current_limit_a) + ", I_lim " +
                 std::to_string(d.current_limit_a));
    EXPECT_TRUE(near_rel(motion.speed_at(kTEnd), run.speed_at_end_m_per_s, 1e-9));
    EXPECT_TRUE(near_rel(motion.distance_at(kTEnd), run.distance_at_end_m, 1e-9));
    if (run.distance_at_end_m == 0.0) {
      ++never_moving;
      EXPECT_FALSE(curve.moves());
      EXPECT_EQ(motion.time_to_distance(1.0), kInf);
      continue;
    }
    const double t = motion.time_to_distance(distance);
    EXPECT_TRUE(near_rel(t, run.time_to_distance_s, 1e-9));
    EXPECT_TRUE(near_rel(motion.distance_at(t), distance, 1e-12));
    // The same pieces in the same order, as the RK4 steps saw them.
    const std::string rk4_pieces(run.pieces.begin(), run.pieces.end());
    EXPECT_EQ(kinds_before(motion, t), rk4_pieces);
    seen.insert(run.pieces.begin(), run.pieces.end());
  }
  EXPECT_EQ(seen, (std::set<char>{'t', 'p', 'f', 'b'}));
  EXPECT_GE(never_moving, 3u);
}

// The pack past its maximum-power point (R_m < M R_b) with a battery limit between
// R_m V / ((R_m + M R_b) M R_b) and V / (R_m + M R_b): I_1 and I_3 cross twice, and the curve is
// full duty, battery-limited, then full duty again.
TEST(PhysicalMotion, FullDutyAndBatteryLimitCrossTwiceInAPackPastItsMaximumPowerPoint) {
  Design d = spec_robot();
  d.motor_resistance_ohm = 0.02;
  d.battery_resistance_ohm = 0.05;
  d.motor_no_load_current_a = 0.0;
  d.current_limit_a = 250.0;
  d.esc_battery_current_limit_a = 100.0;
  d.friction_coefficient = 8.0;  // never traction-limited
  d.total_weight_lb = 10.0;
  d.gearbox_reduction = 5.0;
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  std::string kinds;
  for (std::size_t i = 0; i < curve.size(); ++i) kinds += kind_letter(curve[i].kind);
  EXPECT_EQ(kinds, "fbf");
  // The crossings by hand: I = V_B / (M R_b) at E = V - R V_B / (M R_b), then I = B.
  const double r = 0.02 + 2 * 0.05;
  const double kt = 60.0 / (2.0 * kPi * d.motor_kv_rpm_per_volt);
  EXPECT_TRUE(
      near_rel(curve[0].omega_end_rad_s, (22.2 - r * (22.2 - 0.1 * 100) / 0.1) / kt, 1e-13));
  EXPECT_TRUE(near_rel(curve[1].omega_end_rad_s, (22.2 - r * 100) / kt, 1e-13));
  const PhysicalByHand hand(d);
  const test::Rk4Sprint run = test::rk4_sprint(hand, 5.0, kTEnd, kRk4Step);
  const PhysicalMotion motion(curve);
  EXPECT_TRUE(near_rel(motion.time_to_distance(5.0), run.time_to_distance_s, 1e-9));
  EXPECT_EQ(std::string(run.pieces.begin(), run.pieces.end()), "fbf");
}

// docs/physical-model.md: with R_b = 0, I_0 = 0, no B, n = 1 and a phase limit above the stall
// current V/R_m the curve is the plain motor line eta k_t (V - E) / R_m: the spec model's line with
// tau_0 = (V/R_m) k_t eta and omega_NL = K_v V (s = 1), so the two models agree.
TEST(PhysicalMotion, WithoutSagLimitsOrLossesTheCurveIsThePlainMotorLine) {
  Design d = spec_robot();
  d.battery_resistance_ohm = 0.0;
  d.motor_no_load_current_a = 0.0;
  d.current_limit_a = 2.0 * d.battery_voltage_v / d.motor_resistance_ohm;
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  const double kt = 60.0 / (2.0 * kPi * d.motor_kv_rpm_per_volt);
  for (double omega : {0.0, 100.0, 1000.0, 2500.0, 3000.0}) {
    const double line =
        d.drivetrain_efficiency * kt * (d.battery_voltage_v - kt * omega) / d.motor_resistance_ohm;
    EXPECT_TRUE(near_rel(curve.drive_torque(omega), line, 1e-13)) << omega;
  }
  SimulationSettings physical;
  physical.model = DriveModel::physical;
  Design spec = d;
  spec.current_limit_a = d.battery_voltage_v / d.motor_resistance_ohm;
  const double distance = 16 * kFt;
  const Metrics p = compute_metrics(d, physical, distance);
  const Metrics s = compute_metrics(spec, SimulationSettings{}, distance);
  for (Metric m :
       {Metric::top_speed_mph, Metric::stall_torque_nm, Metric::traction_ratio,
        Metric::pushing_force_robot_n, Metric::max_accel_g, Metric::traction_limited_time_s,
        Metric::traction_current_limit_a, Metric::time_to_distance_s, Metric::speed_at_end_mph}) {
    EXPECT_TRUE(near_rel(p[m], s[m], 1e-12)) << to_string(m);
  }
}

// Traction-limited, the robot accelerates at mu g whatever the motor (no extra inertia), and
// the rolling resistance takes C_rr g of it.
TEST(PhysicalMotion, TractionLimitedAccelerationIsMuGLessRollingResistance) {
  Design d = spec_robot();
  const PhysicalCurve plain_curve(physical_constants(d, Axle::front));
  const PhysicalMotion plain(plain_curve);
  EXPECT_TRUE(near_rel(plain.acceleration_at(0.1), d.friction_coefficient * kG, 1e-14));
  d.rolling_resistance_coefficient = 0.03;
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  const PhysicalMotion rolling(curve);
  EXPECT_TRUE(near_rel(rolling.acceleration_at(0.1), (d.friction_coefficient - 0.03) * kG, 1e-14));
  const Metrics m = compute_physical_metrics(d, SimulationSettings{}, std::nullopt);
  EXPECT_TRUE(near_rel(m[Metric::max_accel_g], d.friction_coefficient - 0.03, 1e-14));
}

// The change of one parameter on a random design, in the direction that cannot make it faster:
// larger resistances, lower limits.
struct Slower {
  const char* what;
  void (*apply)(Design&);
  bool below_maximum_power_only = false;  // the design's B must be at or below the bound below
};

// A battery limit at or below the pack's maximum-power point: one ESC drawing B leaves at least
// half the open-circuit voltage, B <= V_oc / (2 M R_b). Beyond it P = (V_oc - M R_b B) B falls as B
// rises, so there a lower limit buys more power (docs/physical-model.md).
bool battery_limit_below_maximum_power(const Design& d) {
  return !d.has_battery_current_limit() || 2.0 * (2.0 * d.motors_per_side) *
                                                   d.battery_resistance_ohm *
                                                   d.esc_battery_current_limit_a <=
                                               d.battery_voltage_v;
}

TEST(PhysicalMotion, LargerResistancesOrLowerLimitsAreNeverFaster) {
  const Slower changes[] = {
      {"R_m x 1.3", [](Design& d) { d.motor_resistance_ohm *= 1.3; }},
      {"R_b + 0.01", [](Design& d) { d.battery_resistance_ohm += 0.01; }},
      {"I_lim x 0.8", [](Design& d) { d.current_limit_a *= 0.8; }},
      {"B x 0.8", [](Design& d) { d.esc_battery_current_limit_a *= 0.8; }, true},
  };
  SimulationSettings s;
  s.model = DriveModel::physical;
  s.total_time_s = kTEnd;
  for (const Slower& c : changes) {
    std::size_t slower = 0;
    for (const Design& d : test::random_physical_designs(7, 150)) {
      if (c.below_maximum_power_only && !battery_limit_below_maximum_power(d)) continue;
      Design changed = d;
      c.apply(changed);
      const Metrics before = compute_metrics(d, s, 3.0);
      const Metrics after = compute_metrics(changed, s, 3.0);
      EXPECT_GE(after[Metric::time_to_distance_s], before[Metric::time_to_distance_s]) << c.what;
      EXPECT_LE(after[Metric::top_speed_mph], before[Metric::top_speed_mph]) << c.what;
      EXPECT_LE(after[Metric::speed_at_end_mph], before[Metric::speed_at_end_mph]) << c.what;
      if (after[Metric::time_to_distance_s] > before[Metric::time_to_distance_s]) ++slower;
    }
    EXPECT_GE(slower, 5u) << c.what << ": the change should bite on some designs";
  }
}

// Euler's error in the time to a distance halves with the step.
TEST(PhysicalMotion, EulerConvergesAtFirstOrderToTheExactTime) {
  for (const Design& d : test::random_physical_designs(21, 12)) {
    SimulationSettings exact;
    exact.model = DriveModel::physical;
    exact.total_time_s = kTEnd;
    const PhysicalCurve curve(physical_constants(d, Axle::front));
    const PhysicalMotion motion(curve);
    const double distance = 0.5 * motion.distance_at(kTEnd);
    if (!(distance > 0.0)) continue;
    const double t = compute_metrics(d, exact, distance)[Metric::time_to_distance_s];
    double previous = 0.0;
    for (double dt : {2e-3, 1e-3, 5e-4, 2.5e-4}) {
      SimulationSettings euler = exact;
      euler.method = Method::euler;
      euler.time_step_s = dt;
      const double error =
          std::fabs(compute_metrics(d, euler, distance)[Metric::time_to_distance_s] - t);
      EXPECT_LT(error, 50.0 * dt * t);
      if (previous > 0.0 && previous > 1e-9) {
        EXPECT_GT(previous / error, 1.5) << "dt " << dt;
        EXPECT_LT(previous / error, 2.6) << "dt " << dt;
      }
      previous = error;
    }
  }
}

}  // namespace
}  // namespace drivesweep
