// Tests of ExactMotion, the closed-form solution of I_eq dw/dt = tau(w) from rest (spec eqs. 46,
// 57-59). Expected values come from the spec's equations written out here, from a plain RK4
// integration of the same ODE written here, or from tests/data/reference/default-design.json.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/torque_curve.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The ODE's constants for the front axle, from the spec's eqs. (60)-(68) and (44) with
// footnote 2's G-corrected pulley terms, written out independently of derive_constants.
struct Ode {
  double k = 0;          // K_sys, m/rad
  double tau0 = 0;       // N m
  double w_nl = 0;       // rad/s
  double tau_limit = 0;  // N m
  double inertia = 0;    // kg m^2
  double mu = 0;
};

Ode hand_ode(const Design& d) {
  const double m = d.total_weight_lb / 2.0 * kLb;
  const double ratio_f = d.front_pulley_teeth / d.front_motor_pulley_teeth;
  const double ratio_b = d.rear_pulley_teeth / d.rear_motor_pulley_teeth;
  const double gr_f = d.gearbox_reduction * ratio_f;
  const double gr_b = d.gearbox_reduction * ratio_b;
  Ode o;
  o.k = d.front_wheel_diameter_in / 2.0 * kIn / gr_f;
  const double kt = 60.0 / (2.0 * kPi * d.motor_kv_rpm_per_volt);
  o.tau0 = d.current_limit_a * kt * d.drivetrain_efficiency;
  o.w_nl = d.motor_kv_rpm_per_volt * d.battery_voltage_v * d.speed_factor * 2.0 * kPi / 60.0;
  o.tau_limit = d.friction_coefficient * m * kG * o.k;
  o.inertia = m * o.k * o.k + d.front_pulley_inertia_kg_m2 / (gr_f * gr_f) +
              d.rear_pulley_inertia_kg_m2 / (gr_b * gr_b) + d.rotor_inertia_kg_m2;
  o.mu = d.friction_coefficient;
  return o;
}

// The motion the production code builds for a design (as compute_metrics does).
ExactMotion exact_for(const Design& d) {
  const DriveConstants c = derive_constants(d);
  const MotionConstants mc = motion_constants(d, c, Axle::front);
  return ExactMotion(
      clamped_motor_curve(mc.stall_torque_nm, mc.no_load_speed_rad_s, mc.traction_limit_torque_nm),
      mc.inertia_eq_kg_m2, mc.k_sys_m_per_rad);
}

// Classic fixed-step RK4 of w' = min(max(tau0 (1 - w/w_nl), 0), tau_limit) / I, x' = K w, from
// rest, keeping every step. Step h = 1e-5 s: the fastest time constant used here (the beetle,
// T = I w_nl / tau0 ~ 1e-2 s) is 1000 steps, so the truncation error (h/T)^4 / 120 per step is
// ~1e-14 relative and below round-off. The clamp has a kink at the knee speed w_k (where
// tau0 (1 - w/w_nl) = tau_limit): a step across it would lose RK4's order (an O(h^2) local
// error, ~1e-6 rad/s for the beetle), so the step that crosses w_k is split there. Below w_k the
// right side is the constant tau_limit / I, so the time to reach w_k is known in closed form.
class Rk4 {
 public:
  Rk4(const Ode& o, double t_end_s, double h_s = 1e-5)
      : o_(o),
        h_(h_s),
        w_knee_(o.tau0 > o.tau_limit ? o.w_nl * (1.0 - o.tau_limit / o.tau0) : -1.0) {
    const auto n = static_cast<std::size_t>(std::ceil(t_end_s / h_s));
    w_.reserve(n + 1);
    x_.reserve(n + 1);
    double w = 0.0, x = 0.0;
    w_.push_back(w);
    x_.push_back(x);
    for (std::size_t i = 0; i < n; ++i) {
      advance(w, x, h_);
      w_.push_back(w);
      x_.push_back(x);
    }
  }

  [[nodiscard]] std::size_t size() const { return w_.size(); }
  [[nodiscard]] double time(std::size_t i) const { return static_cast<double>(i) * h_; }
  [[nodiscard]] double speed(std::size_t i) const { return o_.k * w_[i]; }
  [[nodiscard]] double distance(std::size_t i) const { return x_[i]; }
  [[nodiscard]] double acceleration(std::size_t i) const { return o_.k * alpha(w_[i]); }

  // Time to reach target_m: the step that crosses it, then bisection on the length of a
  // partial RK4 step from that step's start (monotone in the length, since w > 0).
  [[nodiscard]] double time_to_distance(double target_m) const {
    std::size_t i = 0;
    while (i + 1 < x_.size() && x_[i + 1] < target_m) ++i;
    if (i + 1 == x_.size()) return kInf;
    double lo = 0.0, hi = h_;
    for (int it = 0; it < 200 && lo < hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      double w = w_[i], x = x_[i];
      advance(w, x, mid);
      (x < target_m ? lo : hi) = mid;
    }
    return time(i) + 0.5 * (lo + hi);
  }

 private:
  [[nodiscard]] double alpha(double w) const {
    return std::min(std::max(o_.tau0 * (1.0 - w / o_.w_nl), 0.0), o_.tau_limit) / o_.inertia;
  }
  void step(double& w, double& x, double h) const {
    const double k1 = alpha(w);
    const double k2 = alpha(w + 0.5 * h * k1);
    const double k3 = alpha(w + 0.5 * h * k2);
    const double k4 = alpha(w + h * k3);
    const double v1 = w, v2 = w + 0.5 * h * k1, v3 = w + 0.5 * h * k2, v4 = w + h * k3;
    x += o_.k * h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  // Advances by len, splitting the step at the knee if it crosses it.
  void advance(double& w, double& x, double len) const {
    if (w < w_knee_) {
      const double to_knee = (w_knee_ - w) / (o_.tau_limit / o_.inertia);
      if (to_knee < len) {
        step(w, x, to_knee);
        step(w, x, len - to_knee);
        return;
      }
    }
    step(w, x, len);
  }

  Ode o_;
  double h_;
  double w_knee_;  // -1 when never traction-limited
  std::vector<double> w_, x_;
};

// With the error budget of Rk4 above, exact and RK4 agree far below this (seen: ~1e-12).
constexpr double kRk4Tol = 1e-10;

void expect_matches_rk4(const Design& d, double t_end_s, const std::vector<double>& distances) {
  const Ode o = hand_ode(d);
  const Rk4 rk(o, t_end_s);
  const ExactMotion e = exact_for(d);
  EXPECT_EQ(e.speed_at(0.0), 0.0);
  EXPECT_EQ(e.distance_at(0.0), 0.0);
  // Every 0.01 s.
  for (std::size_t i = 1000; i < rk.size(); i += 1000) {
    const double t = rk.time(i);
    EXPECT_TRUE(near_rel(e.speed_at(t), rk.speed(i), kRk4Tol)) << "speed at t = " << t;
    EXPECT_TRUE(near_rel(e.motor_speed_at(t), rk.speed(i) / o.k, kRk4Tol)) << "t = " << t;
    EXPECT_TRUE(near_rel(e.distance_at(t), rk.distance(i), kRk4Tol)) << "distance at t = " << t;
    // The acceleration falls to ~0 near top speed: compare on the scale of mu g.
    EXPECT_NEAR(e.acceleration_at(t), rk.acceleration(i), kRk4Tol * o.mu * kG) << "t = " << t;
  }
  for (double x : distances) {
    const double t_rk = rk.time_to_distance(x);
    ASSERT_TRUE(std::isfinite(t_rk)) << "RK4 span too short for " << x << " m";
    EXPECT_TRUE(near_rel(e.time_to_distance(x), t_rk, kRk4Tol)) << "distance " << x << " m";
  }
}

Design beetleweight() {
  Design d;
  d.total_weight_lb = 3.0;
  d.front_wheel_diameter_in = 1.5;
  d.rear_wheel_diameter_in = 1.5;
  d.rear_pulley_teeth = 20.0;  // keeps K_rear = K_front with the smaller rear wheel
  return d;
}

Design with_extra_inertia() {
  Design d;
  d.front_pulley_inertia_kg_m2 = 5e-4;
  d.rear_pulley_inertia_kg_m2 = 5e-4;
  d.rotor_inertia_kg_m2 = 1e-5;
  return d;
}

TEST(ExactMotion, TractionLimitedPhaseAcceleratesAtMuG) {
  for (double mu : {1.0, 0.7}) {
    Design d;
    d.friction_coefficient = mu;
    const ExactMotion e = exact_for(d);
    const double t_flat = e.flat_first_segment_time();
    ASSERT_GT(t_flat, 0.0) << "mu = " << mu;
    // a = tau_limit K / (m K^2) = mu g, eq. (73); a few roundings apart.
    for (double f : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999}) {
      const double t = f * t_flat;
      EXPECT_TRUE(near_rel(e.acceleration_at(t), mu * kG, 1e-14)) << "mu " << mu << " t " << t;
      // Constant acceleration from rest: v = mu g t, x = mu g t^2 / 2.
      if (t > 0.0) {
        EXPECT_TRUE(near_rel(e.speed_at(t), mu * kG * t, 1e-14)) << "mu " << mu << " t " << t;
        EXPECT_TRUE(near_rel(e.distance_at(t), 0.5 * mu * kG * t * t, 1e-14))
            << "mu " << mu << " t " << t;
      }
    }
    // After the knee the motor line takes over and the acceleration falls below mu g.
    EXPECT_LT(e.acceleration_at(1.1 * t_flat), mu * kG);
    EXPECT_LT(e.acceleration_at(2.0 * t_flat), e.acceleration_at(1.1 * t_flat));
  }
}

TEST(ExactMotion, TractionLimitedPhaseEndsAtTheKneeSpeed) {
  const Design d;
  const Ode o = hand_ode(d);
  const ExactMotion e = exact_for(d);
  // The knee: tau0 (1 - w/w_NL) = tau_limit; reached at constant acceleration mu g.
  const double w_knee = o.w_nl * (1.0 - o.tau_limit / o.tau0);
  const double t_knee = o.k * w_knee / (o.mu * kG);
  EXPECT_TRUE(near_rel(e.flat_first_segment_time(), t_knee, 1e-13));
  const double ref = test::reference_json("default-design.json")
                         .at("metrics_for_distance_16_ft")
                         .at("traction_limited_time_s")
                         .get<double>();
  EXPECT_TRUE(near_rel(e.flat_first_segment_time(), ref, 1e-9));
  EXPECT_TRUE(near_rel(e.motor_speed_at(t_knee), w_knee, 1e-13));
}

TEST(ExactMotion, SpeedApproachesNoLoadTopSpeedAndNeverExceedsIt) {
  const Design d;
  const Ode o = hand_ode(d);
  const ExactMotion e = exact_for(d);
  const double v_top = o.k * o.w_nl;  // eq. (72)
  // T = I w_NL / tau0 ~ 0.27 s: at 30 s the gap exp(-110) is far below an ulp.
  EXPECT_TRUE(near_rel(e.speed_at(30.0), v_top, 1e-14));
  EXPECT_TRUE(near_rel(e.speed_at(1e4), v_top, 1e-14));
  EXPECT_NEAR(e.acceleration_at(30.0), 0.0, 1e-12);
  double previous = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    const double t = 0.01 * i;
    const double v = e.speed_at(t);
    EXPECT_LE(v, v_top * (1.0 + 1e-15)) << "t = " << t;
    EXPECT_GE(v, previous) << "t = " << t;
    previous = v;
  }
}

TEST(ExactMotion, ExtraInertiaOnlySlowsTheRobot) {
  const ExactMotion base = exact_for(Design{});
  Design front;
  front.front_pulley_inertia_kg_m2 = 5e-4;
  Design rear;
  rear.rear_pulley_inertia_kg_m2 = 5e-4;
  Design rotor;
  rotor.rotor_inertia_kg_m2 = 1e-5;
  for (const Design& d : {front, rear, rotor, with_extra_inertia()}) {
    const ExactMotion slow = exact_for(d);
    for (double x : {0.01, 0.5, 16 * kFt, 10.0, 100.0}) {
      EXPECT_GT(slow.time_to_distance(x), base.time_to_distance(x)) << "distance " << x;
    }
    for (int i = 1; i <= 500; ++i) {
      const double t = 0.01 * i;
      EXPECT_LE(slow.speed_at(t), base.speed_at(t)) << "t = " << t;
      EXPECT_LE(slow.distance_at(t), base.distance_at(t)) << "t = " << t;
    }
    // The flat phase accelerates at tau_limit K / I_eq < mu g.
    const Ode o = hand_ode(d);
    EXPECT_TRUE(near_rel(slow.acceleration_at(0.0), o.tau_limit * o.k / o.inertia, 1e-14));
    EXPECT_LT(slow.acceleration_at(0.0), kG);
  }
}

TEST(ExactMotion, DefaultDesignMatchesRk4) {
  expect_matches_rk4(Design{}, 3.0, {1e-3, 0.1, 0.5, 8 * kFt, 16 * kFt, 24 * kFt, 15.0});
}

TEST(ExactMotion, Rk4ReferenceReproducesReferenceTimes) {
  // Checks the checker: the test's RK4 against the independent reference values.
  const nlohmann::json ref = test::reference_json("default-design.json").at("time_to_distance_s");
  const Rk4 rk(hand_ode(Design{}), 2.0);
  EXPECT_TRUE(near_rel(rk.time_to_distance(8 * kFt), ref.at("8_ft").get<double>(), 1e-9));
  EXPECT_TRUE(near_rel(rk.time_to_distance(16 * kFt), ref.at("16_ft").get<double>(), 1e-9));
  EXPECT_TRUE(near_rel(rk.time_to_distance(24 * kFt), ref.at("24_ft").get<double>(), 1e-9));
}

TEST(ExactMotion, StallBelowTractionLimitIsNeverTractionLimited) {
  Design d;
  d.current_limit_a = 20.0;  // tau0 = 0.109 N m < tau_limit = 0.167 N m
  const Ode o = hand_ode(d);
  ASSERT_LT(o.tau0, o.tau_limit);
  const ExactMotion e = exact_for(d);
  EXPECT_EQ(e.flat_first_segment_time(), 0.0);
  // The motor line from the start: a(0) = tau0 K / I < mu g.
  EXPECT_TRUE(near_rel(e.acceleration_at(0.0), o.tau0 * o.k / o.inertia, 1e-14));
  EXPECT_LT(e.acceleration_at(0.0), kG);
  expect_matches_rk4(d, 4.0, {1e-3, 0.1, 1.0, 16 * kFt, 20.0});
}

TEST(ExactMotion, BeetleweightIsNotSlowedByAnInertiaFloor) {
  // The spec's calculator divides by max(I_eq, 1e-5 kg m^2); a 3 lb robot on 1.5 in wheels has
  // I_eq ~ 1e-6, so that guard would cut its acceleration several-fold. The model has no guard.
  const Design d = beetleweight();
  const Ode o = hand_ode(d);
  EXPECT_GT(o.inertia, 1e-7);
  EXPECT_LT(o.inertia, 1e-5);
  const ExactMotion e = exact_for(d);
  ASSERT_GT(e.flat_first_segment_time(), 0.0);
  EXPECT_TRUE(near_rel(e.acceleration_at(0.0), kG, 1e-14));
  EXPECT_TRUE(near_rel(e.acceleration_at(0.5 * e.flat_first_segment_time()), kG, 1e-14));
  expect_matches_rk4(d, 2.0, {1e-3, 0.1, 1.0, 16 * kFt});
}

TEST(ExactMotion, ExtraInertiaDesignMatchesRk4) {
  expect_matches_rk4(with_extra_inertia(), 3.0, {1e-3, 0.1, 1.0, 16 * kFt, 15.0});
}

TEST(ExactMotion, TimeToDistanceIsSolvedToFullDoublePrecision) {
  const ExactMotion e = exact_for(Design{});
  const double t_flat = e.flat_first_segment_time();
  const double x_flat = e.distance_at(t_flat);
  std::vector<double> distances;
  for (int i = 0; i <= 90; ++i) distances.push_back(std::pow(10.0, -6.0 + 0.1 * i));  // 1e-6..1e3
  for (double f : {0.5, 0.9, 0.999999, 1.0, 1.000001, 1.1, 2.0}) distances.push_back(f * x_flat);
  distances.push_back(std::nextafter(x_flat, 0.0));
  distances.push_back(std::nextafter(x_flat, kInf));
  for (double x : distances) {
    const double t = e.time_to_distance(x);
    ASSERT_TRUE(std::isfinite(t)) << "distance " << x;
    EXPECT_TRUE(near_rel(e.distance_at(t), x, 1e-14)) << "distance " << x << " m, t " << t;
  }
  // Inside the flat phase the time is sqrt(2 x / (mu g)).
  for (double x : {1e-6, 1e-3, 0.1, 0.5 * x_flat, x_flat}) {
    EXPECT_TRUE(near_rel(e.time_to_distance(x), std::sqrt(2.0 * x / kG), 1e-14)) << x;
  }
  EXPECT_TRUE(near_rel(e.time_to_distance(x_flat), t_flat, 1e-14));
  // Increasing in the distance.
  double previous = 0.0;
  for (int i = 0; i <= 90; ++i) {
    const double t = e.time_to_distance(std::pow(10.0, -6.0 + 0.1 * i));
    EXPECT_GT(t, previous);
    previous = t;
  }
}

TEST(ExactMotion, ExponentialPhaseFromRestIsAccurateAtSmallTimes) {
  // Never traction-limited, the motion from rest is x(t) = K w_NL T (u - 1 + exp(-u)), u = t/T,
  // T = I w_NL / tau0; the series sum_{n>=2} (-u)^n / n! evaluates it without cancellation.
  // The header promises full double precision for time_to_distance (and so for the distance
  // it inverts); check both against the series, to the same 1e-14 as the default design.
  Design d;
  d.current_limit_a = 20.0;
  const Ode o = hand_ode(d);
  const double time_constant = o.inertia * o.w_nl / o.tau0;
  const auto series_distance = [&](double t) {
    const double u = t / time_constant;
    double term = 0.5 * u * u, sum = 0.0;
    for (int n = 2; n < 40 && std::fabs(term) > 1e-30 * std::fabs(sum); ++n) {
      sum += term;
      term *= -u / (n + 1);
    }
    return o.k * o.w_nl * time_constant * sum;
  };
  const ExactMotion e = exact_for(d);
  for (double t : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1}) {
    const double x = series_distance(t);
    EXPECT_TRUE(near_rel(e.distance_at(t), x, 1e-14)) << "distance at t = " << t;
    EXPECT_TRUE(near_rel(e.time_to_distance(x), t, 1e-14)) << "time to " << x << " m";
  }
}

TEST(ExactMotion, FarIntoTheExponentialPhaseTimeIsDistanceOverTopSpeedPlusLag) {
  // Long after the knee, x(t) = v_top t - c for a constant c, so equal extra distances take
  // equal extra time at top speed.
  const Ode o = hand_ode(Design{});
  const ExactMotion e = exact_for(Design{});
  const double v_top = o.k * o.w_nl;
  EXPECT_TRUE(
      near_rel(e.time_to_distance(1000.0) - e.time_to_distance(500.0), 500.0 / v_top, 1e-12));
}

TEST(ExactMotion, ZeroDistanceTakesNoTime) {
  const ExactMotion e = exact_for(Design{});
  EXPECT_EQ(e.time_to_distance(0.0), 0.0);
}

TEST(ExactMotion, ZeroCurrentLimitNeverMoves) {
  Design d;
  d.current_limit_a = 0.0;
  const ExactMotion e = exact_for(d);
  for (double x : {1e-9, 1.0, 16 * kFt, 1e6}) {
    const double t = e.time_to_distance(x);
    EXPECT_FALSE(std::isnan(t));
    EXPECT_EQ(t, kInf) << "distance " << x;
  }
  for (double t : {0.0, 0.5, 5.0, 1e6}) {
    EXPECT_EQ(e.speed_at(t), 0.0);
    EXPECT_EQ(e.distance_at(t), 0.0);
    EXPECT_EQ(e.acceleration_at(t), 0.0);
  }
  EXPECT_EQ(e.flat_first_segment_time(), 0.0);
}

}  // namespace
}  // namespace drivesweep
