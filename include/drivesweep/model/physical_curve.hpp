#pragma once
// The physical model's torque-speed curve, per side (docs/physical-model.md, "Equations"). Each ESC
// is a lossless buck converter at full throttle; the phase current it gives at motor speed omega
// (back-EMF E = k_t omega) is the least of
//   full duty, pack sag included:  I_1 = (V_oc - E) / (R_m + M R_b)
//   the phase limit:               I_lim
//   the battery-current limit B:   I_3 = (sqrt(E^2 + 4 R_m P) - E) / (2 R_m), P = (V_oc - M R_b B)
//   B
// and never below 0. Every piece falls with omega, so the available current does too: the curve
// splits into a few segments, each of one kind, on which the motion has a closed form
// (physical_motion.hpp). Pure: no heap, no exceptions.

#include <array>
#include <cstddef>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"

namespace drivesweep {

// Per side, in SI units.
struct PhysicalConstants {
  double k_sys_m_per_rad = 0;           // K, of the chosen axle (eq. 64)
  double torque_constant_nm_per_a = 0;  // k_t = 60 / (2 pi K_v), also the back-EMF in V s/rad
  double torque_per_amp_nm = 0;         // n eta k_t: the side's drive torque per phase amp
  double motors_on_pack = 0;            // M = 2n
  double open_circuit_v = 0;            // V_oc
  double motor_resistance_ohm = 0;      // R_m
  double battery_resistance_ohm = 0;    // R_b
  double phase_limit_a = 0;             // I_lim
  bool has_battery_limit = false;
  double battery_limit_a = 0;           // B, per ESC, when given
  double battery_limit_power_w = 0;     // P = (V_oc - M R_b B) B, one ESC's input at B
  double no_load_current_a = 0;         // I_0
  double traction_limit_torque_nm = 0;  // tau_limit = mu m g K (eq. 68)
  double rolling_torque_nm = 0;         // tau_rr = C_rr m g K
  double inertia_eq_kg_m2 = 0;          // I_eq = m K^2 + pulleys + n rotors (eq. 44)
};

[[nodiscard]] PhysicalConstants physical_constants(const Design& d, Axle axle) noexcept;
// The same from d's derive_constants(d), when the caller has them.
[[nodiscard]] PhysicalConstants physical_constants(const Design& d, const DriveConstants& dc,
                                                   Axle axle) noexcept;

// The kind of a segment: which limit sets the torque that moves the robot.
enum class SegmentKind {
  traction_limited,  // tau_drive >= tau_limit: the floor takes tau_limit (flat)
  phase_limited,     // I_lim (flat)
  full_duty,         // I_1 (a falling straight line)
  battery_limited,   // I_3 (curved)
};

struct CurveSegment {
  SegmentKind kind;
  double omega_start_rad_s;  // covers [omega_start, omega_end)
  double omega_end_rad_s;
  bool ends_at_top_speed;  // omega_end is where tau_net reaches 0: approached, never reached
};

// The pack's state while one ESC draws I_b.
struct PackDraw {
  double esc_current_a = 0;   // I_b, one ESC
  double pack_current_a = 0;  // M I_b
  double pack_voltage_v = 0;  // V_oc - M R_b I_b
};

class PhysicalCurve {
 public:
  static constexpr std::size_t kMaxSegments = 8;

  // The constants' limits and resistances are preconditions: R_m > 0, V_oc - M R_b B > 0.
  explicit PhysicalCurve(const PhysicalConstants& c) noexcept;
  // The curve's values at a speed only, without its segments (moves() is false, size() 0, top
  // speed 0): for a caller that reads the currents, torques and pack draws and no motion.
  struct WithoutSegments {};
  static constexpr WithoutSegments kWithoutSegments{};
  PhysicalCurve(const PhysicalConstants& c, WithoutSegments) noexcept;

  [[nodiscard]] const PhysicalConstants& constants() const noexcept { return c_; }

  // --- the pieces, at back-EMF E (V) -------------------------------------------------------
  [[nodiscard]] double full_duty_current(double emf_v) const noexcept;        // I_1
  [[nodiscard]] double battery_limited_current(double emf_v) const noexcept;  // I_3; +inf: no B

  // --- the curve, at motor speed omega (rad/s) ---------------------------------------------
  [[nodiscard]] double available_current(
      double omega) const noexcept;  // max(0, min(I_1, I_lim, I_3))
  [[nodiscard]] double drive_torque(
      double omega) const noexcept;  // n eta k_t max(I_avail - I_0, 0)
  [[nodiscard]] double applied_torque(double omega) const noexcept;  // min(tau_drive, tau_limit)
  [[nodiscard]] double net_torque(double omega) const noexcept;      // applied - tau_rr
  // The phase current drawn: I_avail, or while traction-limited what tau_limit needs (ideal
  // traction control): min(I_avail, tau_limit / (n eta k_t) + I_0).
  [[nodiscard]] double phase_current(double omega) const noexcept;
  // The pack's state at motor speed omega: at full duty (kind_at(omega) is full_duty) as
  // full_duty_pack_draw, under a limit as pack_draw(phase_current(omega), k_t omega).
  [[nodiscard]] PackDraw pack_draw(double omega) const noexcept;
  // Under a limit (the phase limit, the battery limit or traction control lowers the duty), while
  // each ESC gives phase current I_p at back-EMF E: the smaller root of
  // I_b (V_oc - M R_b I_b) = I_p (E + I_p R_m).
  [[nodiscard]] PackDraw pack_draw(double phase_current_a, double emf_v) const noexcept;
  // The same for an ESC output power c = I_p (E + I_p R_m), W.
  [[nodiscard]] PackDraw pack_draw_at_power(double power_w) const noexcept;
  // At full duty, at a speed omega of a full-duty segment (its ends included): the ESC passes the
  // phase current through, I_b = I_p (sprint_formulas::full_duty_esc_current). The same as the
  // smaller root below the pack's maximum-power point, I_p <= V_oc / (2 M R_b); not past it.
  [[nodiscard]] PackDraw full_duty_pack_draw(double omega) const noexcept;

  // The kind of segment at omega: which limit sets the torque there.
  [[nodiscard]] SegmentKind kind_at(double omega) const noexcept;

  // The phase current that balances the no-load loss and the rolling resistance,
  // I_n = I_0 + tau_rr / (n eta k_t), and the one that makes tau_drive = tau_limit,
  // I_T = I_0 + tau_limit / (n eta k_t).
  [[nodiscard]] double balancing_current() const noexcept { return balance_a_; }
  [[nodiscard]] double traction_current() const noexcept { return traction_a_; }

  // drive_torque(0) and net_torque(0), computed once.
  [[nodiscard]] double stall_torque() const noexcept { return stall_torque_; }
  [[nodiscard]] double net_torque_at_rest() const noexcept { return net_torque_at_rest_; }

  // --- the segments -------------------------------------------------------------------------
  // Whether tau_net > 0 at rest; a design that does not never moves (no segments).
  [[nodiscard]] bool moves() const noexcept { return count_ > 0; }
  // Where tau_net reaches 0 (the top speed); 0 when the design never moves.
  [[nodiscard]] double top_speed_rad_s() const noexcept { return top_speed_; }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] const CurveSegment& operator[](std::size_t i) const noexcept { return seg_[i]; }

 private:
  // The pack's state while each ESC draws esc_current_a.
  [[nodiscard]] PackDraw pack_draw_of_esc(double esc_current_a) const noexcept;
  // The speed at which the available current falls to `current`: the least of the pieces'.
  [[nodiscard]] double speed_where_current_falls_to(double current) const noexcept;
  void build_segments() noexcept;

  PhysicalConstants c_;
  double series_resistance_ohm_ = 0;  // R_m + M R_b
  double balance_a_ = 0;
  double traction_a_ = 0;
  double stall_torque_ = 0;
  double net_torque_at_rest_ = 0;
  double top_speed_ = 0;
  // Segments [0, count_) are set (build_segments); the rest are never read, nor initialised.
  std::array<CurveSegment, kMaxSegments> seg_;
  std::size_t count_ = 0;
};

}  // namespace drivesweep
