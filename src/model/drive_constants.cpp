#include "drivesweep/model/drive_constants.hpp"

#include <cmath>

#include "drivesweep/model/units.hpp"

namespace drivesweep {

DriveConstants derive_constants(const Design& d) noexcept {
  using namespace units;
  DriveConstants c;
  c.mass_per_side_kg = d.total_weight_lb / 2.0 * kKgPerLb;                    // (60)
  c.weight_per_side_n = c.mass_per_side_kg * kStandardGravity;                // (61)
  c.front_wheel_radius_m = d.front_wheel_diameter_in / 2.0 * kMetresPerInch;  // (62)
  c.rear_wheel_radius_m = d.rear_wheel_diameter_in / 2.0 * kMetresPerInch;    // (62)
  c.front_speed_ratio = d.front_pulley_teeth / d.front_motor_pulley_teeth;    // (63)
  c.rear_speed_ratio = d.rear_pulley_teeth / d.rear_motor_pulley_teeth;       // (63)
  c.k_sys_front_m_per_rad =
      c.front_wheel_radius_m / (d.gearbox_reduction * c.front_speed_ratio);  // (64)
  c.k_sys_rear_m_per_rad = c.rear_wheel_radius_m / (d.gearbox_reduction * c.rear_speed_ratio);
  c.torque_constant_nm_per_a = 60.0 / (2.0 * kPi * d.motor_kv_rpm_per_volt);  // (65)
  c.no_load_speed_rad_s =
      d.motor_kv_rpm_per_volt * d.battery_voltage_v * d.speed_factor * kRadPerSecondPerRpm;  // (66)
  c.stall_torque_nm =
      d.current_limit_a * c.torque_constant_nm_per_a * d.drivetrain_efficiency;  // (67)
  // Pulley speeds are omega_m / (G R) (eqs. 13, 19), so their inertia reflects by (G R)^2.
  const double front_reduction = d.gearbox_reduction * c.front_speed_ratio;
  const double rear_reduction = d.gearbox_reduction * c.rear_speed_ratio;
  c.extra_inertia_kg_m2 = d.front_pulley_inertia_kg_m2 / (front_reduction * front_reduction) +
                          d.rear_pulley_inertia_kg_m2 / (rear_reduction * rear_reduction) +
                          d.rotor_inertia_kg_m2;
  return c;
}

double wheel_speed_mismatch_percent(const DriveConstants& c) noexcept {
  return wheel_speed_mismatch_percent(c.k_sys_front_m_per_rad, c.k_sys_rear_m_per_rad);
}

MotionConstants motion_constants(const Design& d, const DriveConstants& c, Axle axle) noexcept {
  MotionConstants m;
  m.k_sys_m_per_rad = axle == Axle::front ? c.k_sys_front_m_per_rad : c.k_sys_rear_m_per_rad;
  m.stall_torque_nm = c.stall_torque_nm;
  m.no_load_speed_rad_s = c.no_load_speed_rad_s;
  m.traction_limit_torque_nm =
      d.friction_coefficient * c.weight_per_side_n * m.k_sys_m_per_rad;  // (68)
  m.inertia_eq_kg_m2 =
      c.mass_per_side_kg * m.k_sys_m_per_rad * m.k_sys_m_per_rad + c.extra_inertia_kg_m2;  // (44)
  return m;
}

NormalLoads normal_loads(const Design& d, const DriveConstants& c) noexcept {
  const double p = d.cog_from_rear_contact_in;
  const double q = d.cog_to_front_contact_in;
  const double front_share = p / (p + q);
  return {c.weight_per_side_n * front_share,
          c.weight_per_side_n * (1.0 - front_share)};  // (31), (33)
}

}  // namespace drivesweep
