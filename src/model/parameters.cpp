#include "drivesweep/model/parameters.hpp"

#include <array>
#include <cmath>

namespace drivesweep {
namespace {

using R = ParameterRule;
constexpr std::array kTable{
    ParameterInfo{"total_weight_lb", &Design::total_weight_lb, R::positive, false, false,
                  "weight lb"},
    ParameterInfo{"friction_coefficient", &Design::friction_coefficient, R::positive, false, false,
                  "mu"},
    ParameterInfo{"motor_kv_rpm_per_volt", &Design::motor_kv_rpm_per_volt, R::positive, false,
                  false, "Kv rpm/V"},
    ParameterInfo{"battery_voltage_v", &Design::battery_voltage_v, R::positive, false, false,
                  "battery V"},
    ParameterInfo{"current_limit_a", &Design::current_limit_a, R::non_negative, false, false,
                  "limit A"},
    ParameterInfo{"speed_factor", &Design::speed_factor, R::unit_interval, false, false,
                  "speed factor", DriveModel::spec},
    ParameterInfo{"drivetrain_efficiency", &Design::drivetrain_efficiency, R::unit_interval, false,
                  false, "efficiency"},
    ParameterInfo{"gearbox_reduction", &Design::gearbox_reduction, R::positive, false, false,
                  "gearbox"},
    ParameterInfo{"front_wheel_diameter_in", &Design::front_wheel_diameter_in, R::positive, false,
                  false, "front wheel in"},
    ParameterInfo{"front_pulley_teeth", &Design::front_pulley_teeth, R::positive, true, false,
                  "front pulley T"},
    ParameterInfo{"front_motor_pulley_teeth", &Design::front_motor_pulley_teeth, R::positive, true,
                  false, "front motor pulley T"},
    ParameterInfo{"rear_wheel_diameter_in", &Design::rear_wheel_diameter_in, R::positive, false,
                  false, "rear wheel in"},
    ParameterInfo{"rear_pulley_teeth", &Design::rear_pulley_teeth, R::positive, true, false,
                  "rear pulley T"},
    ParameterInfo{"rear_motor_pulley_teeth", &Design::rear_motor_pulley_teeth, R::positive, true,
                  false, "rear motor pulley T"},
    ParameterInfo{"front_pulley_inertia_kg_m2", &Design::front_pulley_inertia_kg_m2,
                  R::non_negative, false, true, "front pulley I kg m^2"},
    ParameterInfo{"rear_pulley_inertia_kg_m2", &Design::rear_pulley_inertia_kg_m2, R::non_negative,
                  false, true, "rear pulley I kg m^2"},
    ParameterInfo{"rotor_inertia_kg_m2", &Design::rotor_inertia_kg_m2, R::non_negative, false, true,
                  "rotor I kg m^2"},
    ParameterInfo{"cog_from_rear_contact_in", &Design::cog_from_rear_contact_in, R::non_negative,
                  false, true, "p in"},
    ParameterInfo{"cog_to_front_contact_in", &Design::cog_to_front_contact_in, R::non_negative,
                  false, true, "q in"},
    // The physical model's (physical-model.md, "Parameters").
    ParameterInfo{"motor_resistance_ohm", &Design::motor_resistance_ohm, R::positive, false, false,
                  "R_m ohm", DriveModel::physical},
    ParameterInfo{"motor_no_load_current_a", &Design::motor_no_load_current_a, R::non_negative,
                  false, false, "I_0 A", DriveModel::physical},
    ParameterInfo{"motors_per_side", &Design::motors_per_side, R::positive, true, false,
                  "motors/side", DriveModel::physical},
    ParameterInfo{"battery_resistance_ohm", &Design::battery_resistance_ohm, R::non_negative, false,
                  false, "R_b ohm", DriveModel::physical},
    ParameterInfo{"esc_battery_current_limit_a", &Design::esc_battery_current_limit_a, R::positive,
                  false, true, "battery limit A", DriveModel::physical},
    ParameterInfo{"rolling_resistance_coefficient", &Design::rolling_resistance_coefficient,
                  R::non_negative, false, false, "C_rr", DriveModel::physical},
    ParameterInfo{"motor_heat_capacity_j_per_k", &Design::motor_heat_capacity_j_per_k, R::positive,
                  false, true, "C_th J/K", DriveModel::physical},
};

}  // namespace

std::span<const ParameterInfo> parameter_table() noexcept { return kTable; }

const ParameterInfo* find_parameter(std::string_view name) noexcept {
  for (const auto& info : kTable) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

bool uses(DriveModel model, const ParameterInfo& info) noexcept {
  return !info.only_in_model || *info.only_in_model == model;
}

std::string model_rule_violation(DriveModel model, const ParameterInfo& info) {
  if (uses(model, info)) return {};
  if (model == DriveModel::physical) {
    return "not used by \"model\": \"physical\" (it lumps the battery sag, ESC and winding "
           "losses that model computes from the motor, ESC and pack); remove it";
  }
  return "needs \"model\": \"physical\" (a parameter of the physical model only)";
}

bool is_not_given(const ParameterInfo& info, double value) noexcept {
  if (!info.is_optional) return false;
  if (info.member == &Design::cog_from_rear_contact_in ||
      info.member == &Design::cog_to_front_contact_in) {
    return value < 0.0;  // NaN counts as given, and fails its rule
  }
  return info.rule == R::positive && value == 0.0;
}

std::string whole_number_rule(const ParameterInfo& info) {
  return info.member == &Design::motors_per_side ? "must be a whole number of motors"
                                                 : "must be a whole number of teeth";
}

std::string_view describe(ParameterRule rule) noexcept {
  switch (rule) {
    case R::positive:
      return "> 0";
    case R::unit_interval:
      return "in (0, 1]";
    case R::non_negative:
      return ">= 0";
  }
  return "";
}

std::string parameter_rule_violation(const ParameterInfo& info, double value) {
  bool ok = std::isfinite(value);
  switch (info.rule) {
    case R::positive:
      ok = ok && value > 0.0;
      break;
    case R::unit_interval:
      ok = ok && value > 0.0 && value <= 1.0;
      break;
    case R::non_negative:
      ok = ok && value >= 0.0;
      break;
  }
  if (!ok)
    return "must be " + std::string(describe(info.rule)) +
           (std::isfinite(value) ? "" : " and finite");
  if (info.is_integer && value != std::floor(value)) return whole_number_rule(info);
  return {};
}

}  // namespace drivesweep
