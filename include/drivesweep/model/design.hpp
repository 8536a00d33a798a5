#pragma once
// The design parameters of one drivetrain, in the user units of product.md.
// Defaults are the spec's Table 5 (the calculator's DrivetrainInputTemplate.txt).

namespace drivesweep {

struct Design {
  double total_weight_lb = 30.0;      // whole robot, W
  double friction_coefficient = 1.0;  // mu
  double motor_kv_rpm_per_volt = 1400.0;
  double battery_voltage_v = 22.2;
  double current_limit_a = 80.0;        // I_lim, the ESC current limit
  double speed_factor = 0.85;           // s, scales the no-load speed
  double drivetrain_efficiency = 0.80;  // eta, scales the stall torque
  double gearbox_reduction = 19.0;      // G
  double front_wheel_diameter_in = 2.5;
  double front_pulley_teeth = 20.0;  // T_fp, driven
  double front_motor_pulley_teeth = 30.0;
  double rear_wheel_diameter_in = 3.5;
  double rear_pulley_teeth = 28.0;  // T_bp, driven
  double rear_motor_pulley_teeth = 30.0;
  // Optional inertias (spec eq. 44); 0 reproduces the spec's calculator.
  double front_pulley_inertia_kg_m2 = 0.0;
  double rear_pulley_inertia_kg_m2 = 0.0;
  double rotor_inertia_kg_m2 = 0.0;
  // Optional centre-of-gravity position for the static normal loads (spec Section 5);
  // negative means "not given".
  double cog_from_rear_contact_in = -1.0;  // p
  double cog_to_front_contact_in = -1.0;   // q

  [[nodiscard]] bool has_cog() const noexcept {
    return cog_from_rear_contact_in >= 0.0 && cog_to_front_contact_in >= 0.0;
  }
};

}  // namespace drivesweep
