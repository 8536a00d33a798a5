// Tests of the pack's current at full duty (docs/physical-model.md, "Equations"): at full duty
// (I_1 the least of the three currents, the drive not held at the traction limit) the ESC
// passes the pack's current straight through, I_b = I_p; under a limit I_b is the smaller root
// of the power balance. The two differ past the pack's maximum-power point,
// I_p > V_oc / (2 M R_b), possible only when R_m < M R_b. The peak pack current, the lowest pack
// voltage, the sprint's charge and energy of the exact method, the lanes and Euler are checked
// against a plain implementation written here: RK4 of the speed, the angle and the charge, one
// piece of the curve at a time (each step that crosses into another piece cut where it does), on
// designs past that point and below it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using test::near_rel;
using test::PhysicalByHand;
using namespace test::spec_units;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCoulombsPerMilliampHour = 3.6;
constexpr double kTEnd = 5.0;

// The sprint by the plain implementation: the largest pack current M I_b, the lowest pack voltage
// V_oc - M R_b I_b, the charge int M I_b dt and the energy V_oc times it, to the distance (or to
// t_end when it is not reached); and whether an ESC at full duty drew more than V_oc / (2 M R_b).
struct PlainSprint {
  double time_to_distance_s = kInf;
  double peak_pack_current_a = 0;
  double min_pack_voltage_v = kInf;
  double charge_c = 0;
  double energy_j = 0;
  bool past_maximum_power = false;
};

// One piece of the curve written out from the document, continued past its ends: the phase
// current I_p at speed omega, the net torque it gives, and the ESC's battery current.
struct Piece {
  const PhysicalByHand& hand;
  char kind;  // as PhysicalByHand::piece_at: 't', 'p', 'f' or 'b'

  [[nodiscard]] double phase_current(double omega) const {
    const double e = hand.kt * omega;
    switch (kind) {
      case 't':
        return hand.i_0 + hand.tau_limit / (hand.n * hand.eta * hand.kt);
      case 'p':
        return hand.i_lim;
      case 'f':
        return (hand.v_oc - e) / (hand.r_m + hand.motors * hand.r_b);
      default: {
        const double p = (hand.v_oc - hand.motors * hand.r_b * hand.b) * hand.b;
        return (-e + std::sqrt(e * e + 4.0 * hand.r_m * p)) / (2.0 * hand.r_m);
      }
    }
  }
  [[nodiscard]] double net_torque(double omega) const {
    return hand.n * hand.eta * hand.kt * (phase_current(omega) - hand.i_0) - hand.tau_rr;
  }
  // At full duty I_b = I_p; under a limit the smaller root of I_b (V - M R_b I_b) = I_p (E + I_p
  // R_m), in long double (the quadratic formula cancels when the sag is small).
  [[nodiscard]] double esc_current(double omega) const {
    const double i_p = phase_current(omega);
    if (kind == 'f') return i_p;
    const long double c = static_cast<long double>(i_p) * (hand.kt * omega + i_p * hand.r_m);
    const long double v = hand.v_oc;
    if (hand.r_b == 0.0) return static_cast<double>(c / v);
    const long double a = hand.motors * static_cast<long double>(hand.r_b);
    return static_cast<double>((v - std::sqrt(std::max(v * v - 4.0L * a * c, 0.0L))) / (2.0L * a));
  }
};

// (omega, angle, one ESC's charge).
struct State {
  double omega = 0, angle = 0, charge = 0;
};

// One RK4 step of length h on one piece.
State rk4_step(const Piece& piece, const State& y, double h) {
  const double inertia = piece.hand.inertia;
  const auto f = [&](double omega) {
    return State{piece.net_torque(omega) / inertia, omega, piece.esc_current(omega)};
  };
  const State k1 = f(y.omega);
  const State k2 = f(y.omega + 0.5 * h * k1.omega);
  const State k3 = f(y.omega + 0.5 * h * k2.omega);
  const State k4 = f(y.omega + h * k3.omega);
  const auto mix = [&](double a, double b1, double b2, double b3, double b4) {
    return a + h * (b1 + 2.0 * b2 + 2.0 * b3 + b4) / 6.0;
  };
  return {mix(y.omega, k1.omega, k2.omega, k3.omega, k4.omega),
          mix(y.angle, k1.angle, k2.angle, k3.angle, k4.angle),
          mix(y.charge, k1.charge, k2.charge, k3.charge, k4.charge)};
}

// The least s in (0, h] for which `past(rk4_step(piece, y, s))`, by bisection to the last bit.
template <class Past>
double first_step_where(const Piece& piece, const State& y, double h, Past past) {
  double lo = 0.0, hi = h;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (past(rk4_step(piece, y, mid)) ? hi : lo) = mid;
  }
  return hi;
}

// The plain sprint from rest with steps of h: a step that leaves its piece is cut where it does,
// a step that reaches the distance where it does. Precondition: the design moves.
PlainSprint plain_sprint(const PhysicalByHand& hand, double distance_m, double t_end, double h) {
  const double target = distance_m / hand.k;
  const double knee = hand.r_b > 0.0 ? hand.v_oc / (2.0 * hand.motors * hand.r_b) : kInf;
  PlainSprint out;
  State y;
  double t = 0.0;
  const auto record = [&](const Piece& piece, const State& at) {
    const double esc = piece.esc_current(at.omega);
    out.peak_pack_current_a = std::max(out.peak_pack_current_a, hand.motors * esc);
    out.min_pack_voltage_v =
        std::min(out.min_pack_voltage_v, hand.v_oc - hand.motors * hand.r_b * esc);
    if (piece.kind == 'f' && piece.phase_current(at.omega) > knee) out.past_maximum_power = true;
  };
  Piece piece{hand, hand.piece_at(0.0)};
  record(piece, y);
  while (t < t_end) {
    double step = std::min(h, t_end - t);
    State next = rk4_step(piece, y, step);
    const char kind = piece.kind;
    if (hand.piece_at(next.omega) != kind) {
      step = first_step_where(piece, y, step,
                              [&](const State& s) { return hand.piece_at(s.omega) != kind; });
      next = rk4_step(piece, y, step);
    }
    const bool reaches = next.angle >= target;
    if (reaches) {
      step = first_step_where(piece, y, step, [&](const State& s) { return s.angle >= target; });
      next = rk4_step(piece, y, step);
    }
    record(piece, next);  // the piece's end, before it hands over
    y = next;
    t += step;
    if (reaches) {
      out.time_to_distance_s = t;
      break;
    }
    piece.kind = hand.piece_at(y.omega);
    record(piece, y);  // the next piece's start
  }
  out.charge_c = hand.motors * y.charge;
  out.energy_j = hand.v_oc * out.charge_c;
  return out;
}

SimulationSettings physical_settings(Method method = Method::exact, double dt = 0.02) {
  SimulationSettings s;
  s.model = DriveModel::physical;
  s.method = method;
  s.time_step_s = dt;
  s.total_time_s = kTEnd;
  return s;
}

// studies/physical.json's design (the spec's robot with its assumed motor and pack).
Design physical_study_design() {
  Design d;
  d.motor_resistance_ohm = 0.035;
  d.motor_no_load_current_a = 1.8;
  d.battery_resistance_ohm = 0.015;
  d.motor_heat_capacity_j_per_k = 30.0;
  return d;
}

// The same with two motors per side on a 40 milliohm pack and a 4:1 gearbox: M R_b = 0.16 ohm
// against R_m = 0.035 ohm.
Design past_the_point() {
  Design d = physical_study_design();
  d.motors_per_side = 2.0;
  d.battery_resistance_ohm = 0.04;
  d.gearbox_reduction = 4.0;
  return d;
}

void expect_metrics_match(const Metrics& got, const PlainSprint& want, double tol,
                          const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_TRUE(near_rel(got[Metric::peak_battery_current_a], want.peak_pack_current_a, tol));
  EXPECT_TRUE(near_rel(got[Metric::min_battery_voltage_v], want.min_pack_voltage_v, tol));
  EXPECT_TRUE(
      near_rel(got[Metric::sprint_charge_mah] * kCoulombsPerMilliampHour, want.charge_c, tol));
  EXPECT_TRUE(near_rel(got[Metric::sprint_energy_j], want.energy_j, tol));
}

// By hand: traction-limited from rest (I_avail = min(I_1(0), I_lim) = min(113.8, 80) A is above
// I_T) until I_1 falls to I_T = I_0 + mu m g K / (n eta k_t) = 74.59 A, then full duty with
// I_p falling from I_T. I_T is above the maximum-power point V_oc / (2 M R_b) = 69.375 A, so at
// that hand-over each ESC draws I_T: the pack 4 I_T = 298.4 A at 22.2 - 0.16 I_T = 10.27 V. The
// smaller root would have given at most 4 x 69.375 = 277.5 A and 11.1 V. The traction-limited
// phase covers about 30 ft; the 60 ft sprint runs into full duty.
TEST(PackAtFullDuty, TheExampleByHand) {
  const Design d = past_the_point();
  const double m = 30.0 / 2.0 * kLb;
  const double k = 2.5 / 2.0 * kIn / (4.0 * 20.0 / 30.0);
  const double kt = 60.0 / (2.0 * kPi * 1400.0);
  const double traction_current = 1.8 + 1.0 * m * kG * k / (2.0 * 0.8 * kt);
  ASSERT_GT(traction_current, 22.2 / (2.0 * 4.0 * 0.04));
  ASSERT_LT(traction_current, 80.0);
  ASSERT_GT(22.2 / (0.035 + 4.0 * 0.04), 80.0);  // I_1 at rest: above the phase limit

  const Metrics got = compute_metrics(d, physical_settings(), 60.0 * 12.0 * kIn);
  EXPECT_TRUE(near_rel(got[Metric::peak_battery_current_a], 4.0 * traction_current, 1e-12));
  EXPECT_TRUE(
      near_rel(got[Metric::min_battery_voltage_v], 22.2 - 4.0 * 0.04 * traction_current, 1e-12));
  EXPECT_NEAR(got[Metric::peak_battery_current_a], 298.4, 0.05);
  EXPECT_NEAR(got[Metric::min_battery_voltage_v], 10.27, 0.005);
  // At 16 ft the sprint ends inside the traction-limited phase, under a limit: the smaller root,
  // below the maximum-power point, as before.
  const Metrics short_sprint = compute_metrics(d, physical_settings(), 16.0 * 12.0 * kIn);
  EXPECT_LT(short_sprint[Metric::peak_battery_current_a], 4.0 * 22.2 / (2.0 * 4.0 * 0.04));
}

// Past the maximum-power point through each way into full duty: after the traction limit (the
// example), after the phase limit, and from rest; the exact method, the lanes and Euler.
TEST(PackAtFullDuty, PastTheMaximumPowerPointTheEscPassesThePhaseCurrent) {
  struct Case {
    const char* name;
    Design design;
    double distance_m;
  };
  std::vector<Case> cases;
  cases.push_back(
      {"traction-limited, then full duty (the example)", past_the_point(), 60.0 * 12.0 * kIn});
  Design phase = past_the_point();
  phase.gearbox_reduction = 2.0;  // I_T about 147 A, above I_lim = 100 A, below I_1(0) = 114 A
  phase.current_limit_a = 100.0;
  cases.push_back({"phase-limited, then full duty", phase, 20.0});
  Design rest = past_the_point();
  rest.gearbox_reduction = 2.0;
  rest.current_limit_a = 200.0;  // I_1(0) = 114 A is the least from rest
  cases.push_back({"full duty from rest", rest, 20.0});
  Design knee = physical_study_design();
  knee.battery_resistance_ohm = 0.2;
  knee.motors_per_side = 2.0;
  cases.push_back({"a 200 milliohm pack", knee, 4.0});
  const std::vector<LaneKernel> kernels = supported_lane_kernels();
  for (const Case& c : cases) {
    const PhysicalByHand hand(c.design);
    const PlainSprint want = plain_sprint(hand, c.distance_m, kTEnd, 1e-4);
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(want.past_maximum_power);
    ASSERT_LT(want.time_to_distance_s, kTEnd);
    const Metrics exact = compute_metrics(c.design, physical_settings(), c.distance_m);
    EXPECT_TRUE(near_rel(exact[Metric::time_to_distance_s], want.time_to_distance_s, 1e-9));
    expect_metrics_match(exact, want, 1e-9, "exact");
    for (const LaneKernel kernel : kernels) {
      std::vector<Metrics> batch(1);
      compute_metrics_batch(std::span(&c.design, 1), physical_settings(), c.distance_m, batch,
                            Axle::front, kernel);
      expect_metrics_match(batch[0], want, 1e-9, "lanes");
    }
    // Euler's sums are first order in dt: within a part in 200 at dt = 0.1 ms, where the smaller
    // root was 7 % low on the peak.
    const Metrics euler =
        compute_metrics(c.design, physical_settings(Method::euler, 1e-4), c.distance_m);
    expect_metrics_match(euler, want, 5e-3, "euler");
  }
}

// A design that never moves (the rolling resistance takes more than the drive gives) at full
// duty from rest, past the maximum-power point: each ESC draws I_1(0) = V_oc / (R_m + M R_b)
// throughout.
TEST(PackAtFullDuty, AStandingDesignAtFullDutyDrawsItsFullDutyCurrent) {
  Design d = past_the_point();
  d.gearbox_reduction = 2.0;
  d.current_limit_a = 200.0;
  d.rolling_resistance_coefficient = 0.9;
  const PhysicalByHand hand(d);
  const double stall = 22.2 / (0.035 + 4.0 * 0.04);
  ASSERT_GT(stall, 22.2 / (2.0 * 4.0 * 0.04));
  ASSERT_LT(hand.drive_torque(0.0), hand.tau_rr);
  ASSERT_LT(hand.drive_torque(0.0), hand.tau_limit);
  for (const Method method : {Method::exact, Method::euler}) {
    const Metrics got = compute_metrics(d, physical_settings(method), 3.0);
    SCOPED_TRACE(std::string(to_string(method)));
    EXPECT_EQ(got[Metric::time_to_distance_s], kInf);
    EXPECT_TRUE(near_rel(got[Metric::peak_battery_current_a], 4.0 * stall, 1e-13));
    EXPECT_TRUE(near_rel(got[Metric::min_battery_voltage_v], 22.2 - 0.16 * stall, 1e-13));
    EXPECT_TRUE(near_rel(got[Metric::sprint_charge_mah] * kCoulombsPerMilliampHour,
                         4.0 * stall * kTEnd, 1e-12));
  }
}

// Random designs, most below the maximum-power point (nothing there changes), some past it, with
// and without battery limits: the exact method against the plain implementation.
TEST(PackAtFullDuty, RandomDesignsAgreeWithThePlainImplementation) {
  std::size_t past = 0, below = 0;
  for (const Design& d : test::random_physical_designs(57, 150)) {
    const PhysicalByHand hand(d);
    if (!(hand.net_torque(0.0) > 0.0)) continue;  // never moves
    const double distance = 3.0;
    const PlainSprint want = plain_sprint(hand, distance, kTEnd, 5e-5);  // error below 2e-10
    (want.past_maximum_power ? past : below) += 1;
    const Metrics got = compute_metrics(d, physical_settings(), distance);
    SCOPED_TRACE("R_m " + std::to_string(d.motor_resistance_ohm) + ", R_b " +
                 std::to_string(d.battery_resistance_ohm) + ", n " +
                 std::to_string(d.motors_per_side) + ", B " +
                 std::to_string(d.esc_battery_current_limit_a));
    expect_metrics_match(got, want, 1e-9, "exact");
  }
  EXPECT_GE(past, 8u);
  EXPECT_GE(below, 50u);
}

}  // namespace
}  // namespace drivesweep
