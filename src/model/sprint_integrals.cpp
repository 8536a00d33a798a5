#include "drivesweep/model/sprint_integrals.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/model/detail/portable_exp.hpp"
#include "drivesweep/model/detail/sprint_formulas.hpp"
#include "drivesweep/model/detail/straight_phase.hpp"

namespace drivesweep {
namespace {

using Kind = PhysicalMotion::Kind;
namespace sf = sprint_formulas;

// One ESC's share of a phase: int I_b dt, int I_p^2 R_m dt, and the largest I_b.
struct PhaseCost {
  double esc_charge_c = 0;
  double heat_j = 0;
  double peak_esc_current_a = 0;
};

// A flat phase: the phase current I_p is constant and E = k_t omega grows linearly in time, so
// the ESC's power c = I_p (E + I_p R_m) does too, and with D = V_oc^2 - 4 M R_b c (linear) the
// battery current I_b = (V_oc - sqrt(D)) / (2 M R_b) integrates exactly: the mean of sqrt(D)
// over the phase is (2/3)(r0^2 + r0 r1 + r1^2) / (r0 + r1), r = sqrt(D) at its ends. With
// d = V_oc - r = 4 M R_b c / (V_oc + r) (no cancellation), the mean of I_b is
// (3 V_oc (d0 + d1) - 2 (d0^2 + d0 d1 + d1^2)) / (6 M R_b (r0 + r1)).
PhaseCost flat_cost(const PhysicalCurve& curve, double phase_current_a, double omega0,
                    double omega1, double tau, bool charge_only) noexcept {
  const PhysicalConstants& c = curve.constants();
  const double v = c.open_circuit_v;
  const double sag_ohm = c.motors_on_pack * c.battery_resistance_ohm;
  const double kt = c.torque_constant_nm_per_a;
  const double p0 = phase_current_a * (kt * omega0 + phase_current_a * c.motor_resistance_ohm);
  const double p1 = phase_current_a * (kt * omega1 + phase_current_a * c.motor_resistance_ohm);
  // sqrt(D) at the ends, as pack_draw_at_power computes it; I_b = 2 c / (V_oc + sqrt(D)) there.
  const double r0 = std::sqrt(std::max(v * v - 4.0 * sag_ohm * p0, 0.0));
  const double r1 = std::sqrt(std::max(v * v - 4.0 * sag_ohm * p1, 0.0));
  PhaseCost cost;
  if (sag_ohm == 0.0) {
    cost.esc_charge_c = sf::flat_charge_without_sag(v, p0, p1, tau);
  } else if (!(r0 + r1 > 0.0)) {  // at the pack's maximum-power point throughout
    cost.esc_charge_c = sf::charge_at_maximum_power(v, sag_ohm, tau);
  } else {
    cost.esc_charge_c = sf::flat_sagging_charge(v, sag_ohm, p0, p1, r0, r1, tau);
  }
  if (charge_only) return cost;
  cost.heat_j = phase_current_a * phase_current_a * c.motor_resistance_ohm * tau;
  cost.peak_esc_current_a = std::max(sf::esc_current(p0, v, r0), sf::esc_current(p1, v, r1));
  return cost;
}

// A full-duty phase: I_p = I_n + j0 exp(-tau/T) with j0 = I_p(0) - I_n (I_n balances the
// losses), so int I_p = I_n tau + j0 T g1 and int I_p^2 = I_n^2 tau + 2 I_n j0 T g1 + j0^2 T g2 / 2
// with g1 = -expm1(-tau/T), g2 = -expm1(-2 tau/T) (portable_expm1, which the batch evaluator
// shares). At full duty the ESC passes I_p through, I_b = I_p, so the charge is int I_p dt, past
// the pack's maximum-power point too; I_p falls, so the largest I_b is at the phase's start.
PhaseCost full_duty_cost(const PhysicalMotion& motion, const PhysicalMotion::Phase& p, double tau,
                         bool charge_only) noexcept {
  const PhysicalCurve& curve = motion.curve();
  const PhysicalConstants& c = curve.constants();
  const double balance = curve.balancing_current();
  const double r = c.motor_resistance_ohm + c.motors_on_pack * c.battery_resistance_ohm;
  const double j0 = c.torque_constant_nm_per_a / r * (p.omega_target - p.omega_start);
  const double t_c = p.time_constant_s;
  const double g1 = -portable_expm1(-tau / t_c);
  PhaseCost cost;
  cost.esc_charge_c = sf::full_duty_charge(balance, j0, t_c, tau, g1);
  if (charge_only) return cost;
  const double g2 = -portable_expm1(-2.0 * tau / t_c);
  cost.heat_j = sf::full_duty_heat(c.motor_resistance_ohm, balance, j0, t_c, tau, g1, g2);
  // I_p falls, so the start is the larger end; both are taken (as the batch evaluator does)
  // because below the maximum-power point I_b is the smaller root, whose round-off may not.
  const double end_speed =
      straight_phase::speed_after_decay(p.omega_start, p.omega_target, portable_exp(-tau / t_c));
  cost.peak_esc_current_a = std::max(curve.full_duty_pack_draw(p.omega_start).esc_current_a,
                                     curve.full_duty_pack_draw(end_speed).esc_current_a);
  return cost;
}

// Phase p's cost over its first tau; on a battery arc, arc_u is the point tau reaches. With
// charge_only, only its charge (the same bits).
PhaseCost phase_cost(const PhysicalMotion& motion, const PhysicalMotion::Phase& p, double tau,
                     double arc_u, bool charge_only) noexcept {
  const PhysicalCurve& curve = motion.curve();
  const PhysicalConstants& c = curve.constants();
  switch (p.kind) {
    case Kind::constant_accel: {
      const double current =
          p.segment == SegmentKind::traction_limited ? curve.traction_current() : c.phase_limit_a;
      return flat_cost(curve, current, p.omega_start, motion.omega_in(p, tau), tau, charge_only);
    }
    case Kind::exponential:
      return full_duty_cost(motion, p, tau, charge_only);
    case Kind::battery_arc: {
      // Each ESC draws the power P: I_b is constant; the heat is the arc's closed form.
      PhaseCost cost;
      cost.peak_esc_current_a = curve.pack_draw_at_power(c.battery_limit_power_w).esc_current_a;
      cost.esc_charge_c = cost.peak_esc_current_a * tau;
      if (charge_only) return cost;
      const BatteryArc& arc = *motion.arc();
      cost.heat_j = arc_u == p.u_end && p.arc_end_torque > 0.0
                        ? arc.heat_from(p.arc_start, arc_u, p.arc_end_torque)  // the whole arc
                        : arc.heat_from(p.arc_start, arc_u);
      return cost;
    }
    case Kind::hold:
      break;
  }
  // A constant speed (at rest, for a design that never moves): constant currents.
  const double current = curve.phase_current(p.omega_start);
  PhaseCost cost;
  cost.peak_esc_current_a = curve.pack_draw(p.omega_start).esc_current_a;
  cost.esc_charge_c = cost.peak_esc_current_a * tau;
  cost.heat_j = current * current * c.motor_resistance_ohm * tau;
  return cost;
}

// The totals to `end`; with charge_only, only the charge (the rest left 0).
SprintTotals totals_to(const PhysicalMotion& motion, const PhysicalMotion::Instant& end,
                       bool charge_only) noexcept {
  const double t_end_s = end.t_s;
  double esc_charge = 0;
  double peak_esc = 0;
  double heat = 0;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const PhysicalMotion::Phase& p = motion[i];
    if (i > 0 && !(p.t_start_s < t_end_s)) break;
    const double tau = std::max(0.0, std::min(p.duration_s, t_end_s - p.t_start_s));
    const double arc_u = p.kind != Kind::battery_arc ? 0.0
                         : i == end.phase            ? end.arc_u
                                                     : motion.arc_point_in(p, tau);
    const PhaseCost cost = phase_cost(motion, p, tau, arc_u, charge_only);
    esc_charge += cost.esc_charge_c;
    heat += cost.heat_j;
    peak_esc = std::max(peak_esc, cost.peak_esc_current_a);
  }
  return sprint_totals_of_esc(motion.curve().constants(), esc_charge, peak_esc, heat);
}

}  // namespace

SprintTotals sprint_totals(const PhysicalMotion& motion, double t_end_s) noexcept {
  return sprint_totals(motion, motion.instant_at_time(t_end_s));
}

SprintTotals sprint_totals(const PhysicalMotion& motion,
                           const PhysicalMotion::Instant& end) noexcept {
  return totals_to(motion, end, false);
}

double sprint_charge_c(const PhysicalMotion& motion, const PhysicalMotion::Instant& end) noexcept {
  return totals_to(motion, end, true).charge_c;
}

SprintTotals sprint_totals_of_esc(const PhysicalConstants& c, double esc_charge_c,
                                  double peak_esc_current_a, double heat_j) noexcept {
  SprintTotals s;
  s.peak_pack_current_a = c.motors_on_pack * peak_esc_current_a;
  s.min_pack_voltage_v =
      c.open_circuit_v - c.motors_on_pack * c.battery_resistance_ohm * peak_esc_current_a;
  s.charge_c = c.motors_on_pack * esc_charge_c;
  s.energy_j = c.open_circuit_v * s.charge_c;
  s.motor_heat_j = heat_j;
  return s;
}

}  // namespace drivesweep
