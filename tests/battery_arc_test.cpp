// Tests of BatteryArc, the closed forms of the motion on a battery-limited segment
// (battery_arc.hpp): the time, the angle and the heat between two points against the test's
// adaptive quadrature of the same integrals over s, with C = n eta k_t I_0 + tau_rr exactly 0, tiny
// (where the closed forms' terms nearly cancel) and large; the inverse solves; and the arc's own
// currents.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "drivesweep/model/battery_arc.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "support/near.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep {
namespace {

using test::near_rel;

constexpr double kInf = std::numeric_limits<double>::infinity();

// One ESC limited to B = 40 A on a 22.2 V pack, per side two motors of 0.05 ohm.
PhysicalConstants arc_constants(double no_load_current_a) {
  PhysicalConstants c;
  c.torque_constant_nm_per_a = 60.0 / (2.0 * 3.14159265358979323846 * 1400.0);
  c.torque_per_amp_nm = 2.0 * 0.8 * c.torque_constant_nm_per_a;
  c.motors_on_pack = 4.0;
  c.open_circuit_v = 22.2;
  c.motor_resistance_ohm = 0.05;
  c.battery_resistance_ohm = 0.01;
  c.phase_limit_a = 200.0;
  c.has_battery_limit = true;
  c.battery_limit_a = 40.0;
  c.battery_limit_power_w = (22.2 - 4.0 * 0.01 * 40.0) * 40.0;
  c.no_load_current_a = no_load_current_a;
  c.rolling_torque_nm = 0.0;
  c.inertia_eq_kg_m2 = 13.6 * 0.0025 * 0.0025;
  return c;
}

// The integrals by quadrature over s from s(E_late) up to s(E_early), with
// s(E) = sqrt(E^2 + q) - E, A = n eta k_t / (2 R_m), C = n eta k_t I_0 + tau_rr.
struct ArcByQuadrature {
  double time_s, angle_rad, heat_j;
};
ArcByQuadrature by_quadrature(const PhysicalConstants& c, double e_early, double e_late) {
  const double q = 4.0 * c.motor_resistance_ohm * c.battery_limit_power_w;
  const double a = c.torque_per_amp_nm / (2.0 * c.motor_resistance_ohm);
  const double cc = c.torque_per_amp_nm * c.no_load_current_a + c.rolling_torque_nm;
  const double kt = c.torque_constant_nm_per_a;
  const double inertia = c.inertia_eq_kg_m2;
  const auto s_of = [&](double e) { return std::sqrt(e * e + q) - e; };
  const double lo = s_of(e_late), hi = s_of(e_early);
  const auto time_rate = [&](double s) { return (q + s * s) / (s * s * (a * s - cc)); };
  const auto angle_rate = [&](double s) {
    return (q * q - s * s * s * s) / (s * s * s * (a * s - cc));
  };
  const auto heat_rate = [&](double s) { return (q + s * s) / (a * s - cc); };
  ArcByQuadrature out{};
  out.time_s = inertia / (2.0 * kt) * test::relative_integral(time_rate, lo, hi, 1e-14);
  out.angle_rad = inertia / (4.0 * kt * kt) * test::relative_integral(angle_rate, lo, hi, 1e-14);
  out.heat_j = inertia / (8.0 * c.motor_resistance_ohm * kt) *
               test::relative_integral(heat_rate, lo, hi, 1e-14);
  return out;
}

// Between rest, a back-EMF of 5 V and one of 18 V, for C = 0, C tiny and C large.
TEST(BatteryArc, TimeAngleAndHeatMatchQuadratureForEveryC) {
  for (double i_0 : {0.0, 1e-12, 1e-6, 0.3, 3.0}) {
    const PhysicalConstants c = arc_constants(i_0);
    const BatteryArc arc(c);
    for (const auto& [early, late] : {std::pair{0.0, 5.0}, {5.0, 18.0}, {0.0, 18.0}}) {
      SCOPED_TRACE("I_0 " + std::to_string(i_0) + ", E from " + std::to_string(early) + " to " +
                   std::to_string(late));
      const double u0 = arc.log_torque_at_emf(early), u1 = arc.log_torque_at_emf(late);
      const ArcByQuadrature want = by_quadrature(c, early, late);
      EXPECT_TRUE(near_rel(arc.time_between(u0, u1), want.time_s, 1e-11));
      EXPECT_TRUE(near_rel(arc.angle_between(u0, u1), want.angle_rad, 1e-10));
      EXPECT_TRUE(near_rel(arc.heat_between(u0, u1), want.heat_j, 1e-11));
    }
  }
}

// C tiny against C = 0: the series and the direct forms meet continuously.
TEST(BatteryArc, TinyLossesAreContinuousWithNone) {
  const BatteryArc none(arc_constants(0.0));
  const BatteryArc tiny(arc_constants(1e-15));
  const double u0 = none.log_torque_at_emf(0.0), u1 = none.log_torque_at_emf(12.0);
  const double v0 = tiny.log_torque_at_emf(0.0), v1 = tiny.log_torque_at_emf(12.0);
  EXPECT_TRUE(near_rel(tiny.time_between(v0, v1), none.time_between(u0, u1), 1e-13));
  EXPECT_TRUE(near_rel(tiny.angle_between(v0, v1), none.angle_between(u0, u1), 1e-13));
}

// To full precision relative to the segment; an interval much shorter than the segment is
// the difference of two nearly equal closed forms, good to an ulp of the segment's scale.
TEST(BatteryArc, PointsAfterATimeOrAnAngleInvertTheClosedForms) {
  const BatteryArc arc(arc_constants(1.5));
  const double start = arc.log_torque_at_emf(0.0);
  const double end = arc.log_torque_at_emf(20.0);
  const double whole_time = arc.time_between(start, end);
  const double whole_angle = arc.angle_between(start, end);
  for (const double fraction : {1e-6, 0.01, 0.3, 0.9, 0.999999}) {
    const double tau = fraction * whole_time;
    const double u = arc.point_after_time(start, tau, end);
    EXPECT_LE(std::fabs(arc.time_between(start, u) - tau), 1e-15 * whole_time) << fraction;
    const double angle = fraction * whole_angle;
    const double v = arc.point_after_angle(start, angle, end);
    EXPECT_LE(std::fabs(arc.angle_between(start, v) - angle), 1e-15 * whole_angle) << fraction;
    // The same from the anchor, with the end's angle known (its tangent is a first guess too).
    const double w =
        arc.point_after_angle(arc.anchor(start), angle, end, whole_angle, std::exp(end));
    EXPECT_LE(std::fabs(arc.angle_between(start, w) - angle), 1e-15 * whole_angle) << fraction;
    // reach_angle finds the same point, and its time (from the solve's last point) is the
    // closed form's there.
    const BatteryArc::Reached reached =
        arc.reach_angle(arc.anchor(start), angle, end, whole_angle, std::exp(end));
    EXPECT_EQ(reached.u, w) << fraction;
    EXPECT_LE(std::fabs(reached.time_s - arc.time_between(start, w)), 1e-15 * whole_time)
        << fraction;
    if (fraction >= 0.01) {
      EXPECT_TRUE(near_rel(arc.time_between(start, u), tau, 1e-13)) << fraction;
      EXPECT_TRUE(near_rel(arc.angle_between(start, v), angle, 1e-13)) << fraction;
    }
  }
  // Past the segment's end: its end.
  EXPECT_EQ(arc.point_after_time(start, 2.0 * arc.time_between(start, end), end), end);
  // Towards the top speed the time grows without bound.
  EXPECT_EQ(arc.time_between(start, -kInf), kInf);
  const double far = arc.point_after_time(start, 30.0, -kInf);
  EXPECT_TRUE(near_rel(arc.time_between(start, far), 30.0, 1e-13));
}

// On the arc each ESC draws the power P: I_3 (E + I_3 R_m) = P at every point.
TEST(BatteryArc, ItsPhaseCurrentBuysThePowerOfTheLimit) {
  const PhysicalConstants c = arc_constants(1.0);
  const BatteryArc arc(c);
  for (double e : {0.0, 3.0, 11.0, 19.0}) {
    const double u = arc.log_torque_at_emf(e);
    EXPECT_TRUE(near_rel(arc.emf_at(u), e, 1e-12) || std::fabs(arc.emf_at(u) - e) < 1e-12) << e;
    const double i = arc.current_at(u);
    EXPECT_TRUE(near_rel(i * (e + i * c.motor_resistance_ohm), c.battery_limit_power_w, 1e-13));
  }
}

}  // namespace
}  // namespace drivesweep
