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
                  "speed factor"},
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
};

}  // namespace

std::span<const ParameterInfo> parameter_table() noexcept { return kTable; }

const ParameterInfo* find_parameter(std::string_view name) noexcept {
  for (const auto& info : kTable) {
    if (info.name == name) return &info;
  }
  return nullptr;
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
  if (info.is_integer && value != std::floor(value)) return "must be a whole number of teeth";
  return {};
}

}  // namespace drivesweep
