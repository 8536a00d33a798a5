// Tests of the physical model's metrics (compute_metrics with SimulationSettings::model ==
// DriveModel::physical; docs/physical-model.md, "Metrics"): the kept metrics on the physical curve
// by hand, the sprint's end, the temperature rise, the rear axle, and the batch evaluator giving
// the same bits as one design at a time.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/sprint_integrals.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

SimulationSettings physical_settings() {
  SimulationSettings s;
  s.model = DriveModel::physical;
  return s;
}

// The spec's Table 5 robot on a motor of 0.05 ohm, 1 A no-load current, a 20 milliohm pack and
// some rolling resistance: traction-limited from rest, then full duty.
Design table5_on_a_motor() {
  Design d;
  d.motor_resistance_ohm = 0.05;
  d.motor_no_load_current_a = 1.0;
  d.battery_resistance_ohm = 0.02;
  d.rolling_resistance_coefficient = 0.015;
  return d;
}

TEST(PhysicalMetrics, KeptMetricsOnThePhysicalCurveByHand) {
  const Design d = table5_on_a_motor();
  const Metrics m = compute_metrics(d, physical_settings(), 16 * kFt);
  const double mass = 15.0 * kLb;
  const double k = 2.5 / 2.0 * kIn / (19.0 * 20.0 / 30.0);
  const double kt = 60.0 / (2.0 * kPi * 1400.0);
  const double r = 0.05 + 2.0 * 0.02;  // R_m + M R_b
  const double per_amp = 0.8 * kt;     // n eta k_t
  const double tau_limit = mass * kG * k;
  const double tau_rr = 0.015 * mass * kG * k;
  const double i_n = 1.0 + tau_rr / per_amp;
  const double i_t = 1.0 + tau_limit / per_amp;
  const double stall = per_amp * (80.0 - 1.0);  // I_lim below V / R
  EXPECT_TRUE(near_rel(m[Metric::stall_torque_nm], stall, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_limit_torque_nm], tau_limit, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_ratio], stall / tau_limit, 1e-14));
  EXPECT_EQ(m[Metric::traction_limited_at_stall], 1.0);
  EXPECT_TRUE(near_rel(m[Metric::pushing_force_robot_n], 2.0 * tau_limit / k, 1e-14));
  EXPECT_TRUE(
      near_rel(m[Metric::max_accel_g], (tau_limit - tau_rr) * k / (mass * k * k) / kG, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_current_limit_a], i_t, 1e-14));
  // The top speed: full duty's current falls to I_n at E = V - I_n R.
  EXPECT_TRUE(near_rel(m[Metric::top_speed_mph], k * (22.2 - i_n * r) / kt / kMph, 1e-14));
  // Traction-limited until full duty's current falls to I_T, at constant acceleration.
  const double omega_t = (22.2 - i_t * r) / kt;
  EXPECT_TRUE(near_rel(m[Metric::traction_limited_time_s],
                       omega_t * mass * k * k / (tau_limit - tau_rr), 1e-13));
  // No heat capacity: no temperature rise.
  EXPECT_TRUE(std::isnan(m[Metric::sprint_temperature_rise_k]));
}

TEST(PhysicalMetrics, TheSprintEndsAtTheDistanceOrAtTheSimulatedTime) {
  Design d = table5_on_a_motor();
  d.motor_heat_capacity_j_per_k = 80.0;
  const SimulationSettings s = physical_settings();
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  const PhysicalMotion motion(curve);
  const Metrics to_16ft = compute_metrics(d, s, 16 * kFt);
  const SprintTotals sprint = sprint_totals(motion, motion.time_to_distance(16 * kFt));
  EXPECT_EQ(to_16ft[Metric::peak_battery_current_a], sprint.peak_pack_current_a);
  EXPECT_EQ(to_16ft[Metric::min_battery_voltage_v], sprint.min_pack_voltage_v);
  EXPECT_TRUE(near_rel(to_16ft[Metric::sprint_charge_mah], sprint.charge_c / 3.6, 1e-15));
  EXPECT_EQ(to_16ft[Metric::sprint_energy_j], sprint.energy_j);
  EXPECT_EQ(to_16ft[Metric::sprint_motor_heat_j], sprint.motor_heat_j);
  EXPECT_TRUE(
      near_rel(to_16ft[Metric::sprint_temperature_rise_k], sprint.motor_heat_j / 80.0, 1e-15));
  // No distance, or one not reached: the whole simulated time.
  const SprintTotals whole = sprint_totals(motion, s.total_time_s);
  for (const std::optional<double> distance : {std::optional<double>{}, std::optional(1000.0)}) {
    const Metrics m = compute_metrics(d, s, distance);
    EXPECT_EQ(m[Metric::sprint_motor_heat_j], whole.motor_heat_j);
    EXPECT_TRUE(near_rel(m[Metric::sprint_charge_mah], whole.charge_c / 3.6, 1e-15));
  }
  EXPECT_GT(whole.charge_c, sprint.charge_c);
}

TEST(PhysicalMetrics, ASprintEndingOnABatteryArcTakesTheDistancesPointOnIt) {
  Design d = table5_on_a_motor();
  d.esc_battery_current_limit_a = 20.0;  // traction-limited, the arc, full duty
  const SimulationSettings s = physical_settings();
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  const PhysicalMotion motion(curve);
  ASSERT_EQ(motion.size(), 3u);
  ASSERT_EQ(motion[1].kind, PhysicalMotion::Kind::battery_arc);
  // Half way along the arc's angle.
  const double k = curve.constants().k_sys_m_per_rad;
  const double distance = k * 0.5 * (motion[1].angle_start + motion[2].angle_start);
  const PhysicalMotion::Instant at = motion.instant_at_distance(distance);
  EXPECT_EQ(at.phase, 1u);
  EXPECT_EQ(at.t_s, motion.time_to_distance(distance));
  EXPECT_TRUE(near_rel(motion.distance_at(at.t_s), distance, 1e-14));
  // The point the distance's solve found, and the one a solve by time finds: the same to
  // round-off, so are the sprints to them.
  const PhysicalMotion::Instant by_time = motion.instant_at_time(at.t_s);
  EXPECT_TRUE(near_rel(at.arc_u, by_time.arc_u, 1e-14));
  const SprintTotals sprint = sprint_totals(motion, at);
  const SprintTotals timed = sprint_totals(motion, at.t_s);
  EXPECT_TRUE(near_rel(sprint.motor_heat_j, timed.motor_heat_j, 1e-14));
  EXPECT_EQ(sprint.charge_c, timed.charge_c);
  const Metrics m = compute_metrics(d, s, distance);
  EXPECT_EQ(m[Metric::time_to_distance_s], at.t_s);
  EXPECT_EQ(m[Metric::sprint_motor_heat_j], sprint.motor_heat_j);
}

TEST(PhysicalMetrics, TheRearAxleUsesItsOwnKSys) {
  Design d = table5_on_a_motor();
  d.rear_pulley_teeth = 26.0;  // K_rear != K_front
  const Metrics rear = compute_metrics(d, physical_settings(), 16 * kFt, Axle::rear);
  // The same design with the front axle given the rear's K_sys.
  Design swapped = d;
  swapped.front_wheel_diameter_in = d.rear_wheel_diameter_in;
  swapped.front_pulley_teeth = d.rear_pulley_teeth;
  swapped.front_motor_pulley_teeth = d.rear_motor_pulley_teeth;
  const Metrics front = compute_metrics(swapped, physical_settings(), 16 * kFt);
  for (Metric m : {Metric::top_speed_mph, Metric::time_to_distance_s, Metric::sprint_charge_mah,
                   Metric::traction_limit_torque_nm}) {
    EXPECT_TRUE(near_rel(rear[m], front[m], 1e-13)) << to_string(m);
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// compute_metrics_batch runs physical designs one at a time: every bit as compute_metrics.
TEST(PhysicalMetrics, TheBatchGivesTheBitsOfOneDesignAtATime) {
  const std::vector<Design> designs = test::random_physical_designs(17, 64);
  for (Method method : {Method::exact, Method::euler}) {
    SimulationSettings s = physical_settings();
    s.method = method;
    for (std::size_t i = 0; i < designs.size(); i += kBatchLanes) {
      const std::span<const Design> batch = std::span(designs).subspan(i, kBatchLanes);
      std::array<Metrics, kBatchLanes> out;
      compute_metrics_batch(batch, s, 3.0, out);
      for (std::size_t l = 0; l < batch.size(); ++l) {
        const Metrics one = compute_metrics(batch[l], s, 3.0);
        for (const MetricInfo& mi : metric_table()) {
          EXPECT_TRUE(same_bits(out[l][mi.metric], one[mi.metric])) << mi.name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace drivesweep
