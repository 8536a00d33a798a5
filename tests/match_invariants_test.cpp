// What stays true of the match model (docs/match-model.md, "What stays true"): with alpha = 0
// every sprint takes the plain sprint's time and the first one's loss is sprint_motor_heat_j; the
// energy balance; the steady state under a constant loss; no motor cooler for a larger alpha,
// R_wc or R_ca or a smaller C_w or C_c. And the thermal network's exact solution against the
// document's ODE on its own, and the time series run_match traces.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/thermal_network.hpp"
#include "support/by_hand.hpp"
#include "support/match_cycles.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;
using Kind = MatchSegment::Kind;

SimulationSettings physical() {
  SimulationSettings s;
  s.model = DriveModel::physical;
  return s;
}

// physical-sweep's spec robot with an assumed motor, pack and thermal network.
Design hot_robot() {
  Design d;
  d.speed_factor = 1.0;
  d.motor_resistance_ohm = 0.06;
  d.motor_no_load_current_a = 1.2;
  d.battery_resistance_ohm = 0.015;
  d.motor_winding_to_case_k_per_w = 0.8;
  d.motor_case_to_ambient_k_per_w = 2.5;
  d.motor_heat_capacity_j_per_k = 40.0;
  d.motor_case_heat_capacity_j_per_k = 250.0;
  d.wheelbase_in = 10.0;
  d.track_width_in = 12.0;
  return d;
}

TEST(MatchInvariants, WithoutATemperatureCoefficientEverySprintTakesThePlainSprintsTime) {
  for (const bool battery_limit : {false, true}) {
    Design d = hot_robot();
    d.motor_resistance_temperature_coefficient_per_k = 0.0;
    if (battery_limit) d.esc_battery_current_limit_a = 20.0;
    const Metrics plain = compute_metrics(d, physical(), 16 * kFt);
    const MatchOutcome o = run_match(d, physical(), test::sprint_push_turn_rest(60.0));
    ASSERT_TRUE(o.reachable);
    EXPECT_GE(o.sprints, 4);
    EXPECT_EQ(o.first_sprint_time_s, plain[Metric::time_to_distance_s]);
    EXPECT_EQ(o.last_sprint_time_s, plain[Metric::time_to_distance_s]);
    // The first sprint then a long rest: the match's whole loss is the sprint's.
    Match one;
    one.duration_s = 100.0;
    one.cycle = {{Kind::sprint, 16 * kFt}, {Kind::rest, 1000.0}};
    const MatchOutcome first = run_match(d, physical(), one);
    EXPECT_EQ(first.sprints, 1);
    EXPECT_TRUE(near_rel(first.winding_loss_j, plain[Metric::sprint_motor_heat_j], 1e-13));
    EXPECT_TRUE(near_rel(first.charge_mah, plain[Metric::sprint_charge_mah], 1e-13));
    EXPECT_TRUE(near_rel(first.energy_j, plain[Metric::sprint_energy_j], 1e-13));
  }
}

TEST(MatchInvariants, TheLossIsTheHeatStoredPlusTheHeatGivenToTheAir) {
  for (const double duration : {7.3, 40.0, 151.0}) {
    const Design d = hot_robot();
    const MatchOutcome o = run_match(d, physical(), test::sprint_push_turn_rest(duration));
    ASSERT_TRUE(o.reachable);
    const double stored = d.motor_heat_capacity_j_per_k * (o.end_winding_c - 25.0) +
                          d.motor_case_heat_capacity_j_per_k * (o.end_case_c - 25.0);
    EXPECT_TRUE(near_rel(o.heat_to_ambient_j + stored, o.winding_loss_j, 1e-11));
    EXPECT_GT(o.heat_to_ambient_j, 0.0);
  }
}

// A push for some sixty of the slow time constants: T_w -> T_a + P (R_wc + R_ca), T_c -> T_a + P
// R_ca, with P = i_p^2 R_m and i_p what the traction limit needs (tau_limit / (n eta k_t) + I_0).
TEST(MatchInvariants, AConstantLossSettlesAtTheSteadyState) {
  Design d = hot_robot();
  d.motor_resistance_temperature_coefficient_per_k = 0.0;
  d.ambient_temperature_c = 31.0;
  const test::PhysicalByHand hand(d);
  ASSERT_GT(hand.drive_torque(0.0), hand.tau_limit);
  const double current = hand.tau_limit / (hand.n * hand.eta * hand.kt) + hand.i_0;
  const double loss = current * current * d.motor_resistance_ohm;
  Match m;
  m.duration_s = 50000.0;
  m.cycle = {{Kind::push, 50000.0}};
  const MatchOutcome o = run_match(d, physical(), m);
  EXPECT_TRUE(near_rel(o.end_winding_c - 31.0, loss * (0.8 + 2.5), 1e-12));
  EXPECT_TRUE(near_rel(o.end_case_c - 31.0, loss * 2.5, 1e-12));
  EXPECT_TRUE(near_rel(o.peak_winding_c, o.end_winding_c, 1e-12));
  EXPECT_TRUE(std::isnan(o.winding_limit_time_s));
  // And the network alone, from a hot start with no loss, back to the ambient.
  const ThermalNetwork net(0.8, 2.5, 40.0, 250.0);
  const ThermalNetwork::State cooled =
      net.after(net.from_rises(60.0, 20.0), ExponentialLoss::constant(0.0), 1e5);
  EXPECT_LT(std::fabs(net.winding_rise(cooled)), 1e-12);
  EXPECT_LT(std::fabs(net.case_rise(cooled)), 1e-12);
}

// One parameter scaled through `factors`: the peak and end winding temperatures never fall.
void never_cooler(const std::function<void(Design&, double)>& set,
                  const std::vector<double>& factors) {
  double peak = -1e300, end = -1e300;
  for (const double f : factors) {
    Design d = hot_robot();
    set(d, f);
    const MatchOutcome o = run_match(d, physical(), test::sprint_push_turn_rest(90.0));
    ASSERT_TRUE(o.reachable);
    EXPECT_GE(o.peak_winding_c, peak);
    EXPECT_GE(o.end_winding_c, end);
    peak = o.peak_winding_c;
    end = o.end_winding_c;
  }
}

TEST(MatchInvariants, NoLargerCoefficientOrResistanceOrSmallerCapacityMakesAMotorCooler) {
  const std::vector<double> up{0.25, 0.5, 1.0, 2.0, 4.0};
  const std::vector<double> down{4.0, 2.0, 1.0, 0.5, 0.25};
  never_cooler([](Design& d, double f) { d.motor_resistance_temperature_coefficient_per_k *= f; },
               up);
  never_cooler([](Design& d, double f) { d.motor_winding_to_case_k_per_w *= f; }, up);
  never_cooler([](Design& d, double f) { d.motor_case_to_ambient_k_per_w *= f; }, up);
  never_cooler([](Design& d, double f) { d.motor_heat_capacity_j_per_k *= f; }, down);
  never_cooler([](Design& d, double f) { d.motor_case_heat_capacity_j_per_k *= f; }, down);
}

// The network's exact solution under a loss of three exponentials (a full-duty phase's shape,
// one decay equal to the fast mode's rate), against RK4 on the document's ODE at a fine step.
TEST(MatchInvariants, TheNetworkSolvesItsOdeExactly) {
  const double r_wc = 0.6, r_ca = 3.0, c_w = 25.0, c_c = 400.0;
  const ThermalNetwork net(r_wc, r_ca, c_w, c_c);
  ExponentialLoss loss;
  loss.terms = 3;
  loss.coefficient = {40.0, 300.0, -120.0};
  loss.decay = {0.0, -net.rate(1), 7.0};
  const double w0 = 12.0, c0 = 5.0, tau = 9.0;
  const test::NetworkByRk4 want =
      test::network_by_rk4(r_wc, r_ca, c_w, c_c, loss, w0, c0, tau, 90000);
  const ThermalNetwork::State end = net.after(net.from_rises(w0, c0), loss, tau);
  EXPECT_TRUE(near_rel(net.winding_rise(end), want.winding_rise, 1e-12));
  EXPECT_TRUE(near_rel(net.case_rise(end), want.case_rise, 1e-12));
  EXPECT_TRUE(near_rel(loss.heat(tau), want.heat_j, 1e-12));
}

TEST(MatchInvariants, TheTraceRunsFromTheStartToTheEndThroughEveryStep) {
  const Design d = hot_robot();
  SimulationSettings s = physical();
  s.time_step_s = 0.05;
  std::vector<MatchSample> trace;
  const MatchOutcome o = run_match(d, s, test::sprint_push_turn_rest(20.0), &trace);
  ASSERT_TRUE(o.reachable);
  ASSERT_GE(trace.size(), 400u);
  EXPECT_EQ(trace.front().t_s, 0.0);
  EXPECT_EQ(trace.front().winding_c, 25.0);
  EXPECT_EQ(trace.back().t_s, 20.0);
  EXPECT_EQ(trace.back().winding_c, o.end_winding_c);
  EXPECT_EQ(trace.back().case_c, o.end_case_c);
  EXPECT_TRUE(near_rel(trace.back().charge_mah, o.charge_mah, 1e-15));
  double peak = 0.0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    EXPECT_GE(trace[i].t_s, trace[i - 1].t_s);
    EXPECT_GE(trace[i].charge_mah, trace[i - 1].charge_mah * (1 - 1e-15));
    EXPECT_GE(trace[i].segment, trace[i - 1].segment);
    peak = std::max(peak, trace[i].winding_c);
    if (trace[i].kind == Kind::rest) {
      EXPECT_EQ(trace[i].pack_current_a, 0.0);
    } else {
      EXPECT_GT(trace[i].pack_current_a, 0.0);
    }
  }
  EXPECT_LE(peak, o.peak_winding_c);
  EXPECT_GT(peak, o.peak_winding_c - 0.5);
}

}  // namespace
}  // namespace drivesweep
