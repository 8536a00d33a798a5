#include "drivesweep/model/physical_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drivesweep/model/detail/physical_curve_formulas.hpp"
#include "drivesweep/model/detail/sprint_formulas.hpp"

namespace drivesweep {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
namespace pf = physical_formulas;
}  // namespace

PhysicalConstants physical_constants(const Design& d, Axle axle) noexcept {
  return physical_constants(d, derive_constants(d), axle);
}

PhysicalConstants physical_constants(const Design& d, const DriveConstants& dc,
                                     Axle axle) noexcept {
  const MotionConstants mc = motion_constants(d, dc, axle);
  PhysicalConstants c;
  const double n = d.motors_per_side;
  c.k_sys_m_per_rad = mc.k_sys_m_per_rad;
  c.torque_constant_nm_per_a = dc.torque_constant_nm_per_a;  // (65)
  c.torque_per_amp_nm = n * d.drivetrain_efficiency * dc.torque_constant_nm_per_a;
  c.motors_on_pack = 2.0 * n;
  c.open_circuit_v = d.battery_voltage_v;
  c.motor_resistance_ohm = d.motor_resistance_ohm;
  c.battery_resistance_ohm = d.battery_resistance_ohm;
  c.phase_limit_a = d.current_limit_a;
  c.has_battery_limit = d.has_battery_current_limit();
  if (c.has_battery_limit) {
    const double b = d.esc_battery_current_limit_a;
    c.battery_limit_a = b;
    c.battery_limit_power_w =
        (d.battery_voltage_v - c.motors_on_pack * d.battery_resistance_ohm * b) * b;
  }
  c.no_load_current_a = d.motor_no_load_current_a;
  c.traction_limit_torque_nm = mc.traction_limit_torque_nm;  // (68)
  c.rolling_torque_nm =
      d.rolling_resistance_coefficient * dc.weight_per_side_n * mc.k_sys_m_per_rad;
  // motion_constants counts one rotor (eq. 44); a side turns n of them.
  c.inertia_eq_kg_m2 = mc.inertia_eq_kg_m2 + (n - 1.0) * d.rotor_inertia_kg_m2;
  return c;
}

PhysicalCurve::PhysicalCurve(const PhysicalConstants& c, WithoutSegments) noexcept
    : c_(c),
      series_resistance_ohm_(c.motor_resistance_ohm + c.motors_on_pack * c.battery_resistance_ohm) {
  balance_a_ = c_.no_load_current_a + c_.rolling_torque_nm / c_.torque_per_amp_nm;
  traction_a_ = c_.no_load_current_a + c_.traction_limit_torque_nm / c_.torque_per_amp_nm;
  stall_torque_ = drive_torque(0.0);
  net_torque_at_rest_ = std::min(stall_torque_, c_.traction_limit_torque_nm) - c_.rolling_torque_nm;
}

PhysicalCurve::PhysicalCurve(const PhysicalConstants& c) noexcept
    : PhysicalCurve(c, kWithoutSegments) {
  if (net_torque_at_rest_ > 0.0) {
    top_speed_ = speed_where_current_falls_to(balance_a_);
    build_segments();
  }
}

double PhysicalCurve::full_duty_current(double emf_v) const noexcept {
  return pf::full_duty_current(c_.open_circuit_v, emf_v, series_resistance_ohm_);
}

// (sqrt(E^2 + q) - E) / (2 R_m) with q = 4 R_m P, written as 2 P / (sqrt(E^2 + q) + E) so that
// nothing cancels at high speed.
double PhysicalCurve::battery_limited_current(double emf_v) const noexcept {
  if (!c_.has_battery_limit) return kInf;
  const double p = c_.battery_limit_power_w;
  const double root = std::sqrt(pf::battery_root_argument(emf_v, c_.motor_resistance_ohm, p));
  return pf::battery_limited_current(p, emf_v, root);
}

double PhysicalCurve::available_current(double omega) const noexcept {
  const double emf = c_.torque_constant_nm_per_a * omega;
  return pf::available_current(full_duty_current(emf), c_.phase_limit_a,
                               battery_limited_current(emf));
}

double PhysicalCurve::drive_torque(double omega) const noexcept {
  return pf::drive_torque(c_.torque_per_amp_nm, available_current(omega), c_.no_load_current_a);
}

double PhysicalCurve::applied_torque(double omega) const noexcept {
  return std::min(drive_torque(omega), c_.traction_limit_torque_nm);
}

double PhysicalCurve::net_torque(double omega) const noexcept {
  return applied_torque(omega) - c_.rolling_torque_nm;
}

double PhysicalCurve::phase_current(double omega) const noexcept {
  return std::min(available_current(omega), traction_a_);
}

// The smaller root of M R_b I_b^2 - V_oc I_b + c = 0, c = I_p (E + I_p R_m), as
// 2 c / (V_oc + sqrt(V_oc^2 - 4 M R_b c)) so that nothing cancels when the sag is small.
PackDraw PhysicalCurve::pack_draw(double phase_current_a, double emf_v) const noexcept {
  return pack_draw_at_power(phase_current_a * (emf_v + phase_current_a * c_.motor_resistance_ohm));
}

PackDraw PhysicalCurve::pack_draw_at_power(double power) const noexcept {
  const double v = c_.open_circuit_v;
  const double sag_ohm = c_.motors_on_pack * c_.battery_resistance_ohm;
  const double discriminant = std::max(v * v - 4.0 * sag_ohm * power, 0.0);
  return pack_draw_of_esc(sprint_formulas::esc_current(power, v, std::sqrt(discriminant)));
}

PackDraw PhysicalCurve::pack_draw_of_esc(double esc_current_a) const noexcept {
  PackDraw p;
  p.esc_current_a = esc_current_a;
  p.pack_current_a = c_.motors_on_pack * esc_current_a;
  p.pack_voltage_v =
      c_.open_circuit_v - c_.motors_on_pack * c_.battery_resistance_ohm * esc_current_a;
  return p;
}

PackDraw PhysicalCurve::full_duty_pack_draw(double omega) const noexcept {
  const double phase = phase_current(omega);
  const double smaller_root = pack_draw(phase, c_.torque_constant_nm_per_a * omega).esc_current_a;
  return pack_draw_of_esc(sprint_formulas::full_duty_esc_current(
      phase, smaller_root, c_.open_circuit_v, c_.motors_on_pack * c_.battery_resistance_ohm));
}

PackDraw PhysicalCurve::pack_draw(double omega) const noexcept {
  if (kind_at(omega) == SegmentKind::full_duty) return full_duty_pack_draw(omega);
  return pack_draw(phase_current(omega), c_.torque_constant_nm_per_a * omega);
}

// I_avail(omega) > I iff every piece is above I (the pieces all fall), so the available current
// falls to I where the first piece does: I_1 = I at E = V_oc - I (R_m + M R_b), I_3 = I at
// E = (P - R_m I^2) / I; the flat I_lim is at or below I everywhere or nowhere.
double PhysicalCurve::speed_where_current_falls_to(double current) const noexcept {
  return pf::speed_where_current_falls_to(current, c_.open_circuit_v, series_resistance_ohm_,
                                          c_.motor_resistance_ohm, c_.battery_limit_power_w,
                                          c_.torque_constant_nm_per_a, c_.phase_limit_a,
                                          c_.has_battery_limit);
}

// physical_formulas::segment_kind at back-EMF k_t omega.
SegmentKind PhysicalCurve::kind_at(double omega) const noexcept {
  const double kind = pf::segment_kind(c_.open_circuit_v, c_.torque_constant_nm_per_a * omega,
                                       series_resistance_ohm_, c_.motor_resistance_ohm,
                                       c_.battery_limit_power_w, c_.phase_limit_a, traction_a_,
                                       c_.traction_limit_torque_nm, c_.has_battery_limit);
  return static_cast<SegmentKind>(static_cast<int>(kind));
}

// Every speed where the kind can change, in closed form: where two pieces cross (I_1 = I_lim,
// I_3 = I_lim, and I_1 = I_3, whose roots are I = B and I = (V_oc - M R_b B) / (M R_b)) and where
// the available current falls to I_T (the end of the traction-limited region). Each interval
// between them is labelled by the kind at its midpoint, and neighbours of one kind are merged.
void PhysicalCurve::build_segments() noexcept {
  const double kt = c_.torque_constant_nm_per_a;
  const double r = series_resistance_ohm_;
  double cuts[5] = {kInf, kInf, kInf, kInf, kInf};  // the ones between rest and top speed
  std::size_t n = 0;
  auto add_emf = [&](double emf) {
    const double omega = emf / kt;
    if (omega > 0.0 && omega < top_speed_) cuts[n++] = omega;
  };
  add_emf(c_.open_circuit_v - c_.phase_limit_a * r);  // I_1 = I_lim
  if (c_.has_battery_limit) {
    const double b = c_.battery_limit_a;
    const double sag_ohm = c_.motors_on_pack * c_.battery_resistance_ohm;
    if (c_.phase_limit_a > 0.0) {
      add_emf((c_.battery_limit_power_w -
               c_.motor_resistance_ohm * c_.phase_limit_a * c_.phase_limit_a) /
              c_.phase_limit_a);  // I_3 = I_lim
    }
    add_emf(c_.open_circuit_v - b * r);  // I_1 = I_3 = B
    if (sag_ohm > 0.0) {                 // I_1 = I_3 = (V_oc - M R_b B) / (M R_b)
      add_emf(c_.open_circuit_v - (c_.open_circuit_v - sag_ohm * b) / sag_ohm * r);
    }
  }
  const double traction_end = speed_where_current_falls_to(traction_a_);
  if (traction_end > 0.0 && traction_end < top_speed_) cuts[n++] = traction_end;
  pf::sort_cuts(cuts);  // the n cuts first, in order

  double start = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double end = i < n ? cuts[i] : top_speed_;
    if (!(end > start)) continue;  // a repeated cut
    const SegmentKind kind = kind_at(0.5 * (start + end));
    if (count_ > 0 && seg_[count_ - 1].kind == kind) {
      seg_[count_ - 1].omega_end_rad_s = end;
    } else {
      seg_[count_++] = {kind, start, end, false};
    }
    start = end;
  }
  if (count_ > 0) seg_[count_ - 1].ends_at_top_speed = true;
}

}  // namespace drivesweep
