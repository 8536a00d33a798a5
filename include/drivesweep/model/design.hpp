#pragma once
// The design parameters of one drivetrain, in the user units of docs/study-format.md.
// Defaults are the spec's Table 5 (the calculator's DrivetrainInputTemplate.txt).

#include <cstddef>
#include <cstring>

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
  // The physical model's motor, ESC and pack (docs/physical-model.md, "Parameters"); the spec model
  // uses none of them. A value of 0 where the rule says > 0 means "not given".
  double motor_resistance_ohm = 0.0;            // R_m, phase to phase; required by that model
  double motor_no_load_current_a = 0.0;         // I_0
  double motors_per_side = 1.0;                 // n
  double battery_resistance_ohm = 0.0;          // R_b, pack and wiring, shared by every motor
  double esc_battery_current_limit_a = 0.0;     // B, per ESC; 0: no battery-side limit
  double rolling_resistance_coefficient = 0.0;  // C_rr
  double motor_heat_capacity_j_per_k = 0.0;     // C_th (C_w), of one motor's windings; 0: not given
  // The match model's (docs/match-model.md, "Parameters"); physical model only. A value of 0 where
  // the rule says > 0 means "not given".
  double motor_winding_to_case_k_per_w = 0.0;                       // R_wc
  double motor_case_to_ambient_k_per_w = 0.0;                       // R_ca
  double motor_case_heat_capacity_j_per_k = 0.0;                    // C_c
  double motor_resistance_temperature_coefficient_per_k = 0.00393;  // alpha, copper
  double ambient_temperature_c = 25.0;                              // T_a
  double motor_max_winding_temperature_c = 0.0;                     // T_max; 0: no limit
  double battery_capacity_mah = 0.0;                                // Q
  double wheelbase_in = 0.0;                                        // L, front to rear axle
  double track_width_in = 0.0;                                      // W_t, wheel centre lines
  double yaw_inertia_kg_m2 = 0.0;  // J; 0: a uniform plate over the wheels' footprint

  [[nodiscard]] bool has_cog() const noexcept {
    return cog_from_rear_contact_in >= 0.0 && cog_to_front_contact_in >= 0.0;
  }
  [[nodiscard]] bool has_battery_current_limit() const noexcept {
    return esc_battery_current_limit_a > 0.0;
  }
  [[nodiscard]] bool has_heat_capacity() const noexcept {
    return motor_heat_capacity_j_per_k > 0.0;
  }
  // The two-node thermal network's four parameters are all given (R_wc, R_ca, C_w, C_c).
  [[nodiscard]] bool has_thermal_network() const noexcept {
    return motor_winding_to_case_k_per_w > 0.0 && motor_case_to_ambient_k_per_w > 0.0 &&
           motor_heat_capacity_j_per_k > 0.0 && motor_case_heat_capacity_j_per_k > 0.0;
  }
  [[nodiscard]] bool has_winding_limit() const noexcept {
    return motor_max_winding_temperature_c > 0.0;
  }
  [[nodiscard]] bool has_battery_capacity() const noexcept { return battery_capacity_mah > 0.0; }
  // The footprint a pivot turn needs (L and W_t).
  [[nodiscard]] bool has_footprint() const noexcept {
    return wheelbase_in > 0.0 && track_width_in > 0.0;
  }
};

// Design is its doubles in a row: the batch kernel reads them by number.
inline constexpr std::size_t kDesignFieldCount = 36;
static_assert(sizeof(Design) == kDesignFieldCount * sizeof(double));

// The number of a field among Design's doubles (total_weight_lb is 0).
[[nodiscard]] inline std::size_t design_field_index(double Design::*field) noexcept {
  static const Design probe;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*field)) -
                                  reinterpret_cast<const char*>(&probe)) /
         sizeof(double);
}

// Field number `index` of a design (index < kDesignFieldCount), read and written.
[[nodiscard]] inline double design_field(const Design& d, std::size_t index) noexcept {
  double value;
  std::memcpy(&value, reinterpret_cast<const char*>(&d) + index * sizeof(double), sizeof value);
  return value;
}
inline void set_design_field(Design& d, std::size_t index, double value) noexcept {
  std::memcpy(reinterpret_cast<char*>(&d) + index * sizeof(double), &value, sizeof value);
}

}  // namespace drivesweep
