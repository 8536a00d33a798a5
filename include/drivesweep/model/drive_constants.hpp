#pragma once
// The constants of the drivetrain model (spec Sections 4-11), per side, in SI units.

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

// Which axle's system constant drives the motion. The spec's calculator uses the front
// (Section 10); the rear gives the other bound of what a mismatched drivetrain does.
enum class Axle { front, rear };

struct DriveConstants {
  double mass_per_side_kg = 0;          // eq. (60)
  double weight_per_side_n = 0;         // eq. (61)
  double front_wheel_radius_m = 0;      // eq. (62)
  double rear_wheel_radius_m = 0;       // eq. (62)
  double front_speed_ratio = 0;         // R_f, eq. (63)
  double rear_speed_ratio = 0;          // R_b, eq. (63)
  double k_sys_front_m_per_rad = 0;     // eq. (64)
  double k_sys_rear_m_per_rad = 0;      // r_bw / (G R_b), Section 10
  double torque_constant_nm_per_a = 0;  // k_t, eq. (65)
  double no_load_speed_rad_s = 0;       // omega_NL, eq. (66)
  double stall_torque_nm = 0;           // tau_0, eq. (67)
  // Reflected pulley and rotor inertia, eq. (44) with footnote 2's G-corrected pulley terms.
  double extra_inertia_kg_m2 = 0;
};

// The quantities the equation of motion needs, for one chosen axle's K_sys.
struct MotionConstants {
  double k_sys_m_per_rad = 0;           // K_sys
  double stall_torque_nm = 0;           // tau_0
  double no_load_speed_rad_s = 0;       // omega_NL
  double traction_limit_torque_nm = 0;  // tau_limit = mu m g K_sys, eq. (68)
  double inertia_eq_kg_m2 = 0;          // I_eq = m K_sys^2 + extra, eqs. (44), (69)
};

// Static normal loads of one side at rest, spec eqs. (31), (33).
struct NormalLoads {
  double front_n = 0;
  double rear_n = 0;
};

[[nodiscard]] DriveConstants derive_constants(const Design& d) noexcept;

// K_sys of one axle, r_w / (G R) with r_w = d/2 in metres and R = driven / motor pulley teeth
// (eqs. 62-64). derive_constants uses it for both axles; so does the pruned sweep.
[[nodiscard]] inline double axle_k_sys_m_per_rad(double wheel_diameter_in, double gearbox_reduction,
                                                 double pulley_teeth,
                                                 double motor_pulley_teeth) noexcept {
  const double radius_m = wheel_diameter_in / 2.0 * units::kMetresPerInch;
  return radius_m / (gearbox_reduction * (pulley_teeth / motor_pulley_teeth));
}

// 100 |K_front - K_rear| / K_front: how far the rear axle is from rolling at the front's speed.
[[nodiscard]] inline double wheel_speed_mismatch_percent(double k_front, double k_rear) noexcept {
  return 100.0 * (k_front > k_rear ? k_front - k_rear : k_rear - k_front) / k_front;
}
[[nodiscard]] double wheel_speed_mismatch_percent(const DriveConstants& c) noexcept;

[[nodiscard]] MotionConstants motion_constants(const Design& d, const DriveConstants& c,
                                               Axle axle) noexcept;

// Requires d.has_cog() and p + q > 0.
[[nodiscard]] NormalLoads normal_loads(const Design& d, const DriveConstants& c) noexcept;

}  // namespace drivesweep
