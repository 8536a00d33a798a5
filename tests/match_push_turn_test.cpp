// The push and pivot-turn metrics (docs/match-model.md, "Metrics", "The pivot turn") by hand on
// the spec's robot with a simple motor (no pack resistance, no no-load current): its push and
// its half turn are traction-limited throughout, so each is a formula; the push's time to the
// winding limit against RK4 on the network's ODE.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "drivesweep/model/match.hpp"
#include "support/by_hand.hpp"
#include "support/match_by_hand.hpp"
#include "support/near.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

Design simple_robot() {
  Design d;  // 30 lb, mu 1, 1400 rpm/V, 22.2 V, 80 A, eta 0.8, G 19, 2.5 in wheels, 20:30
  d.speed_factor = 1.0;
  d.motor_resistance_ohm = 0.06;
  d.wheelbase_in = 10.0;
  d.track_width_in = 12.0;
  return d;
}

SimulationSettings physical() {
  SimulationSettings s;
  s.model = DriveModel::physical;
  return s;
}

// By hand: m = 15 lb, K = 1.25 in / (19 * 20/30), k_t = 60 / (2 pi 1400).
struct Hand {
  double m = 15 * kLb;
  double k = 1.25 * kIn / (19.0 * 20.0 / 30.0);
  double kt = 60.0 / (2.0 * kPi * 1400.0);
  double tau_limit = m * kG * k;                          // mu = 1
  double stall = 0.8 * kt * std::min(22.2 / 0.06, 80.0);  // the 80 A phase limit
  double traction_current = tau_limit / (0.8 * kt);
};

TEST(MatchPushTurn, ThePushDrawsWhatTheTractionLimitNeeds) {
  const Hand h;
  ASSERT_GT(h.stall, h.tau_limit);  // traction-limited at rest
  const PushTurnMetrics p = compute_push_turn_metrics(simple_robot(), physical());
  EXPECT_TRUE(near_rel(p.push_phase_current_a, h.traction_current, 1e-13));
  // Under traction control with R_b = 0: I_b = I_p (0 + I_p R_m) / V_oc per ESC, two ESCs.
  const double esc = h.traction_current * h.traction_current * 0.06 / 22.2;
  EXPECT_TRUE(near_rel(p.push_battery_current_a, 2.0 * esc, 1e-13));
  // No thermal network, no winding limit: no time to it.
  EXPECT_TRUE(std::isnan(p.push_time_to_winding_limit_s));
}

TEST(MatchPushTurn, TheHalfTurnOfASquareishRobotByHand) {
  const Hand h;
  const double a = 5 * kIn, b = 6 * kIn;
  const double tau_turn = h.tau_limit * a / std::sqrt(a * a + b * b);
  const double c = b / (a * a + b * b);
  const PushTurnMetrics p = compute_push_turn_metrics(simple_robot(), physical());
  EXPECT_TRUE(near_rel(p.turn_force_ratio, h.tau_limit / tau_turn, 1e-13));
  // Top rate: at full duty, 0.8 k_t (V - k_t w) / R_m = tau_turn; Omega = c K w.
  const double top = (22.2 - 0.06 * tau_turn / (0.8 * h.kt)) / h.kt;
  EXPECT_TRUE(near_rel(p.pivot_turn_rate_deg_per_s, top * h.k * c * 180.0 / kPi, 1e-12));
  // The half turn: traction-limited throughout (checked below), so constant acceleration
  // (tau_limit - tau_turn) / I_t with I_t = m_t K^2, m_t = J c^2 / 2, J = W (L^2 + W_t^2) / 12,
  // over the surface's pi / c.
  const double j = 30 * kLb * (100.0 + 144.0) * kIn * kIn / 12.0;
  const double inertia = j * c * c / 2.0 * h.k * h.k;
  const double accel = (h.tau_limit - tau_turn) / inertia;
  const double time = std::sqrt(2.0 * kPi / c / h.k / accel);
  const double traction_end = (22.2 - 0.06 * h.traction_current) / h.kt;  // I_1 = I_T
  ASSERT_LT(accel * time, traction_end);
  EXPECT_TRUE(near_rel(p.pivot_180_time_s, time, 1e-12));
  // A given yaw inertia replaces the plate's.
  Design heavy = simple_robot();
  heavy.yaw_inertia_kg_m2 = 4.0 * j;
  const PushTurnMetrics q = compute_push_turn_metrics(heavy, physical());
  EXPECT_TRUE(near_rel(q.pivot_180_time_s, 2.0 * time, 1e-12));
  EXPECT_EQ(q.pivot_turn_rate_deg_per_s, p.pivot_turn_rate_deg_per_s);
}

TEST(MatchPushTurn, ARobotThatCannotPivot) {
  Design d = simple_robot();
  d.wheelbase_in = 30.0;
  d.track_width_in = 3.0;
  d.rolling_resistance_coefficient = 0.05;
  const Hand h;
  const double a = 15 * kIn, b = 1.5 * kIn;
  const double resisting = h.tau_limit * a / std::sqrt(a * a + b * b) + 0.05 * h.m * kG * h.k;
  const PushTurnMetrics p = compute_push_turn_metrics(d, physical());
  EXPECT_TRUE(near_rel(p.turn_force_ratio, h.tau_limit / resisting, 1e-13));
  EXPECT_LT(p.turn_force_ratio, 1.0);
  EXPECT_EQ(p.pivot_turn_rate_deg_per_s, 0.0);
  EXPECT_EQ(p.pivot_180_time_s, std::numeric_limits<double>::infinity());
  // Without the footprint there is no turn to speak of.
  d.wheelbase_in = 0.0;
  const PushTurnMetrics none = compute_push_turn_metrics(d, physical());
  EXPECT_TRUE(std::isnan(none.turn_force_ratio));
  EXPECT_TRUE(std::isnan(none.pivot_180_time_s));
}

TEST(MatchPushTurn, TheTimeToTheWindingLimitAtTheLimitsResistance) {
  Design d = simple_robot();
  d.motor_winding_to_case_k_per_w = 0.8;
  d.motor_case_to_ambient_k_per_w = 2.5;
  d.motor_heat_capacity_j_per_k = 40.0;
  d.motor_case_heat_capacity_j_per_k = 250.0;
  d.motor_max_winding_temperature_c = 120.0;
  const Hand h;
  // R(T_max) = R_m (1 + alpha (120 - 25)); the traction-limited current does not depend on it.
  const double r = 0.06 * (1.0 + 0.00393 * 95.0);
  const double loss = h.traction_current * h.traction_current * r;
  ASSERT_GT(loss * 3.3, 95.0);
  const PushTurnMetrics p = compute_push_turn_metrics(d, physical());
  EXPECT_TRUE(
      near_rel(p.push_time_to_winding_limit_s, test::rk4_time_to_rise(d, loss, 95.0, 1e-3), 1e-10));
  // Better cooled, the steady state T_a + P (R_wc + R_ca) stays below the limit: never reached.
  d.motor_winding_to_case_k_per_w = 0.1;
  d.motor_case_to_ambient_k_per_w = 0.2;
  ASSERT_LT(loss * 0.3, 95.0);
  EXPECT_TRUE(std::isnan(compute_push_turn_metrics(d, physical()).push_time_to_winding_limit_s));
}

}  // namespace
}  // namespace drivesweep

namespace drivesweep {
namespace {

// What a design lacks for a match: each thermal parameter by name, and the footprint only when
// the cycle turns; without them the match is unreachable.
TEST(MatchRequirements, EachMissingParameterIsNamed) {
  Match m;
  m.duration_s = 10.0;
  m.cycle = {{MatchSegment::Kind::sprint, 4.0}, {MatchSegment::Kind::rest, 1.0}};
  Design d = simple_robot();
  d.wheelbase_in = 0.0;
  d.motor_heat_capacity_j_per_k = 30.0;
  std::vector<std::string> names;
  for (const RangeProblem& p : match_problems(d, m)) names.push_back(p.field);
  EXPECT_EQ(names, (std::vector<std::string>{"motor_winding_to_case_k_per_w",
                                             "motor_case_to_ambient_k_per_w",
                                             "motor_case_heat_capacity_j_per_k"}));
  EXPECT_FALSE(run_match(d, physical(), m).reachable);
  d.motor_winding_to_case_k_per_w = 0.8;
  d.motor_case_to_ambient_k_per_w = 2.5;
  d.motor_case_heat_capacity_j_per_k = 250.0;
  EXPECT_TRUE(match_problems(d, m).empty());
  EXPECT_TRUE(run_match(d, physical(), m).reachable);
  m.cycle.push_back({MatchSegment::Kind::turn, kPi});
  ASSERT_EQ(match_problems(d, m).size(), 1u);
  EXPECT_EQ(match_problems(d, m)[0].field, "wheelbase_in");
  EXPECT_EQ(match_problems(d, m)[0].rule,
            "must be given: a turn in the match needs the wheels' footprint");
  EXPECT_FALSE(run_match(d, physical(), m).reachable);
}

}  // namespace
}  // namespace drivesweep
