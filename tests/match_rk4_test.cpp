// The match model against a plain RK4 integration of the document's equations
// (tests/support/match_by_hand: the motion, the thermal network and the pack's charge stepped
// together, no code of src/model), on random physical designs through matches that hold every
// kind of segment, a segment cut by the match's end, a robot that cannot pivot, a sprint that is
// not reached and a winding that reaches its limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "support/by_hand.hpp"
#include "support/match_by_hand.hpp"
#include "support/match_cycles.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using Kind = MatchSegment::Kind;

constexpr double kMovingStep = 4e-5;
constexpr double kStillStep = 1e-3;
constexpr double kCoarseMovingStep = 4e-4;
constexpr double kTolerance = 1e-9;

// The worst relative disagreement seen, for the report.
double worst = 0.0;

// |got - want| within kTolerance of `scale`.
::testing::AssertionResult agrees(const char* what, double got, double want, double scale) {
  if (std::isnan(got) && std::isnan(want)) return ::testing::AssertionSuccess();
  const double error = std::fabs(got - want) / scale;
  if (error == error) worst = std::max(worst, error);
  if (error <= kTolerance) return ::testing::AssertionSuccess();
  char text[160];
  std::snprintf(text, sizeof text, "%s: got %.17g, RK4 %.17g, error %.3g of %.6g", what, got, want,
                error, scale);
  return ::testing::AssertionFailure() << text;
}

SimulationSettings physical_settings(double total_time_s) {
  SimulationSettings s;
  s.model = DriveModel::physical;
  s.total_time_s = total_time_s;
  return s;
}

// A thermal network, a footprint and a winding coefficient drawn for each design.
std::vector<Design> match_designs(std::uint64_t seed, std::size_t count) {
  std::vector<Design> designs = test::random_physical_designs(seed, count);
  std::mt19937_64 bits(seed + 1);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
  };
  for (Design& d : designs) {
    d.motor_winding_to_case_k_per_w = uniform(0.2, 2.0);
    d.motor_case_to_ambient_k_per_w = uniform(0.5, 5.0);
    d.motor_heat_capacity_j_per_k = uniform(10.0, 200.0);
    d.motor_case_heat_capacity_j_per_k = uniform(50.0, 800.0);
    d.motor_resistance_temperature_coefficient_per_k = uniform(0.0, 0.006);
    d.ambient_temperature_c = uniform(10.0, 40.0);
    // Low enough a friction and wide enough a track for most of them to pivot.
    d.friction_coefficient = uniform(0.3, 0.9);
    d.wheelbase_in = uniform(4.0, 10.0);
    d.track_width_in = uniform(8.0, 16.0);
    if (uniform(0.0, 1.0) < 0.3) d.yaw_inertia_kg_m2 = uniform(0.01, 0.5);
    d.battery_capacity_mah = uniform(500.0, 5000.0);
  }
  return designs;
}

struct Coverage {
  int compared = 0, unreachable = 0, cut = 0, limit = 0;
};

void compare(const Design& d, const SimulationSettings& s, const Match& m, Coverage& seen) {
  const MatchOutcome got = run_match(d, s, m);
  const test::MatchByHand want = test::rk4_match(d, s.total_time_s, m, kMovingStep, kStillStep);
  ASSERT_EQ(got.reachable, want.reachable);
  ++seen.compared;
  if (!want.reachable) {
    ++seen.unreachable;
    EXPECT_TRUE(std::isnan(got.peak_winding_c));
    return;
  }
  seen.cut += want.cut_segments;
  const double rise = want.peak_winding_c - d.ambient_temperature_c;
  EXPECT_TRUE(agrees("peak T_w", got.peak_winding_c, want.peak_winding_c, rise));
  EXPECT_TRUE(agrees("end T_w", got.end_winding_c, want.end_winding_c, rise));
  EXPECT_TRUE(agrees("end T_c", got.end_case_c, want.end_case_c, rise));
  EXPECT_TRUE(agrees("charge", got.charge_mah, want.charge_mah, want.charge_mah));
  EXPECT_TRUE(agrees("energy", got.energy_j, want.energy_j, want.energy_j));
  EXPECT_TRUE(agrees("loss", got.winding_loss_j, want.winding_loss_j, want.winding_loss_j));
  EXPECT_TRUE(agrees("heat to ambient", got.heat_to_ambient_j, want.heat_to_ambient_j,
                     want.winding_loss_j));
  EXPECT_EQ(got.sprints, want.sprints);
  EXPECT_TRUE(agrees("first sprint", got.first_sprint_time_s, want.first_sprint_time_s,
                     want.first_sprint_time_s));
  EXPECT_TRUE(agrees("last sprint", got.last_sprint_time_s, want.last_sprint_time_s,
                     want.last_sprint_time_s));
  EXPECT_EQ(std::isnan(got.winding_limit_time_s), std::isnan(want.winding_limit_time_s));
  if (!std::isnan(want.winding_limit_time_s)) {
    ++seen.limit;
    EXPECT_TRUE(agrees("limit time", got.winding_limit_time_s, want.winding_limit_time_s,
                       want.winding_limit_time_s));
  }
}

TEST(MatchRk4, AgreesOnRandomDesignsThroughEverySegmentKind) {
  Coverage seen;
  int limited = 0;
  const SimulationSettings s = physical_settings(5.0);
  const Match m = test::sprint_push_turn_rest(23.7);  // cut inside the third cycle
  std::size_t i = 0;
  for (Design d : match_designs(31, 8)) {
    SCOPED_TRACE("design " + std::to_string(i++) + ": R_m " +
                 std::to_string(d.motor_resistance_ohm) + ", B " +
                 std::to_string(d.esc_battery_current_limit_a));
    // Every other design gets a winding limit halfway up a coarse run's peak.
    if (i % 2 == 0) {
      const test::MatchByHand coarse = test::rk4_match(d, 5.0, m, kCoarseMovingStep, kStillStep);
      if (coarse.reachable) {
        d.motor_max_winding_temperature_c =
            d.ambient_temperature_c + 0.5 * (coarse.peak_winding_c - d.ambient_temperature_c);
        ++limited;
      }
    }
    compare(d, s, m, seen);
  }
  EXPECT_GE(seen.compared - seen.unreachable, 5);
  EXPECT_GE(seen.cut, 3);
  EXPECT_GE(seen.limit, 2);
  EXPECT_GE(limited, 2);
  std::printf("[ worst relative disagreement with RK4: %.3g ]\n", worst);
}

// A battery-limited arc (a low battery limit B, no traction limit) in every sprint and turn.
TEST(MatchRk4, AgreesOnABatteryLimitedDesign) {
  Design d = match_designs(7, 1).front();
  d.esc_battery_current_limit_a = 12.0;
  d.battery_resistance_ohm = 0.02;
  d.current_limit_a = 200.0;
  d.friction_coefficient = 1.5;
  ASSERT_EQ(test::PhysicalByHand(d).piece_at(0.0), 'b');  // from rest
  Coverage seen;
  compare(d, physical_settings(5.0), test::sprint_push_turn_rest(14.1), seen);
  EXPECT_EQ(seen.compared - seen.unreachable, 1);
}

// A long, narrow robot with rolling resistance whose motors hold it at the traction limit:
// tau_turn + tau_rr > tau_limit, so it cannot pivot, and its match is unreachable.
TEST(MatchRk4, ARobotThatCannotPivotCannotPlayItsMatch) {
  Design d = match_designs(5, 1).front();
  d.wheelbase_in = 30.0;
  d.track_width_in = 3.0;
  d.rolling_resistance_coefficient = 0.05;
  d.current_limit_a = 250.0;
  const test::PhysicalByHand hand(d);
  const double a = 15.0, b = 1.5;
  ASSERT_GT(hand.tau_limit * a / std::sqrt(a * a + b * b) + hand.tau_rr,
            std::min(hand.drive_torque(0.0), hand.tau_limit));
  Coverage seen;
  compare(d, physical_settings(5.0), test::sprint_push_turn_rest(20.0), seen);
  EXPECT_EQ(seen.unreachable, 1);
  // Without the turn the same robot plays.
  Match straight = test::sprint_push_turn_rest(20.0);
  straight.cycle.erase(straight.cycle.begin() + 2);
  compare(d, physical_settings(5.0), straight, seen);
  EXPECT_EQ(seen.unreachable, 1);
}

// A sprint of 60 m in a simulation of 2 s is never reached; a match that cuts it short (at
// 1 s) is unreachable all the same.
TEST(MatchRk4, ASprintNotReachedMakesTheMatchUnreachable) {
  const Design d = match_designs(11, 1).front();
  Match m;
  m.duration_s = 30.0;
  m.cycle = {{Kind::rest, 1.0}, {Kind::sprint, 60.0}};
  Coverage seen;
  compare(d, physical_settings(2.0), m, seen);
  m.duration_s = 2.0;
  compare(d, physical_settings(2.0), m, seen);
  EXPECT_EQ(seen.unreachable, 2);
}

// A push that heats the winding past its limit inside a segment, then a cut push.
TEST(MatchRk4, AWindingThatReachesItsLimitWhilePushing) {
  Design d;  // the spec's robot with an assumed motor, pack and network
  d.speed_factor = 1.0;
  d.motor_resistance_ohm = 0.06;
  d.motor_no_load_current_a = 1.2;
  d.battery_resistance_ohm = 0.015;
  d.motor_winding_to_case_k_per_w = 0.8;
  d.motor_case_to_ambient_k_per_w = 2.5;
  d.motor_case_heat_capacity_j_per_k = 250.0;
  d.motor_heat_capacity_j_per_k = 15.0;
  d.motor_max_winding_temperature_c = d.ambient_temperature_c + 20.0;
  Match m;
  m.duration_s = 40.5;
  m.cycle = {{Kind::push, 10.0}, {Kind::rest, 3.0}, {Kind::sprint, 3.0}};
  Coverage seen;
  compare(d, physical_settings(5.0), m, seen);
  EXPECT_EQ(seen.limit, 1);
  EXPECT_EQ(seen.cut, 1);
}

}  // namespace
}  // namespace drivesweep

namespace drivesweep {
namespace {

// A light winding tied closely to its case, hottest inside the sprint (on a full-duty phase, and
// with a battery limit on a battery-limited arc).
TEST(MatchRk4, AWindingHottestInsideASprint) {
  for (const double battery_limit : {0.0, 25.0}) {
    const Design d = test::light_winding_tied_to_case(battery_limit);
    Match m;
    m.duration_s = 6.0;
    m.cycle = {{Kind::sprint, 14.0}, {Kind::rest, 3.0}};
    Coverage seen;
    compare(d, physical_settings(5.0), m, seen);
    EXPECT_EQ(seen.compared - seen.unreachable, 1);
    // The sprint's end is cooler than its peak.
    Match sprint_only = m;
    sprint_only.cycle = {{Kind::sprint, 14.0}};
    sprint_only.duration_s = run_match(d, physical_settings(5.0), m).first_sprint_time_s;
    const MatchOutcome end = run_match(d, physical_settings(5.0), sprint_only);
    EXPECT_GT(end.peak_winding_c, end.end_winding_c + 1.0);
  }
}

}  // namespace
}  // namespace drivesweep
