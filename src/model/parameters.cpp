#include "drivesweep/model/parameters.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace drivesweep {
namespace {

using R = ParameterRule;

// Hard bounds (outside: an error) leave room for any drive that could be built, three orders of
// magnitude and more past the plausible ranges, and stop where the model's products and
// quotients (K_sys = r / (G R), I_eq = m K_sys^2, tau_0 = I k_t eta, ...) would overflow,
// underflow or divide by a denormal. Plausible ranges (outside: a warning) span the drives of
// combat robots from fairyweights (150 g) to heavyweights and of FRC robots.
constexpr ValueRange kLengthHardIn{1e-3, 1e4};
constexpr ValueRange kTeethHard{1, 1e4};
constexpr ValueRange kTeethPlausible{8, 150};
constexpr ValueRange kWheelPlausibleIn{0.5, 12};
constexpr ValueRange kInertiaHardKgM2{0, 1e3};
constexpr ValueRange kInertiaPlausibleKgM2{0, 1e-2};
constexpr ValueRange kFactorHard{1e-3, 1};
constexpr ValueRange kFactorPlausible{0.5, 1};

constexpr std::array kTable{
    ParameterInfo{.name = "total_weight_lb",
                  .member = &Design::total_weight_lb,
                  .rule = R::positive,
                  .unit = "lb",
                  .label = "weight lb",
                  .hard = {1e-3, 1e5},
                  .plausible = {0.1, 400},
                  .description = "The whole robot's weight W; each side carries half"},
    ParameterInfo{.name = "friction_coefficient",
                  .member = &Design::friction_coefficient,
                  .rule = R::positive,
                  .unit = "",
                  .label = "mu",
                  .hard = {1e-3, 100},
                  .plausible = {0.1, 2},
                  .description = "Wheel-to-floor friction coefficient mu: the traction limit"},
    ParameterInfo{.name = "motor_kv_rpm_per_volt",
                  .member = &Design::motor_kv_rpm_per_volt,
                  .rule = R::positive,
                  .unit = "rpm/V",
                  .label = "Kv rpm/V",
                  .hard = {1e-2, 1e6},
                  .plausible = {10, 20000},
                  .description = "Motor speed constant K_v (k_t = 60 / (2 pi K_v))"},
    ParameterInfo{.name = "battery_voltage_v",
                  .member = &Design::battery_voltage_v,
                  .rule = R::positive,
                  .unit = "V",
                  .label = "battery V",
                  .hard = {1e-3, 1e4},
                  .plausible = {3, 60},
                  .description = "Battery voltage V: sets the no-load speed"},
    ParameterInfo{.name = "current_limit_a",
                  .member = &Design::current_limit_a,
                  .rule = R::non_negative,
                  .unit = "A",
                  .label = "limit A",
                  .hard = {0, 1e5},
                  .plausible = {1, 500},
                  .description = "ESC current limit I_lim: sets the stall torque I_lim k_t eta"},
    ParameterInfo{.name = "speed_factor",
                  .member = &Design::speed_factor,
                  .rule = R::unit_interval,
                  .unit = "",
                  .label = "speed factor",
                  .hard = kFactorHard,
                  .plausible = kFactorPlausible,
                  .description = "s: the share of K_v V reached at no load (sag, ESC and "
                                 "winding losses)",
                  .only_in_model = DriveModel::spec},
    ParameterInfo{.name = "drivetrain_efficiency",
                  .member = &Design::drivetrain_efficiency,
                  .rule = R::unit_interval,
                  .unit = "",
                  .label = "efficiency",
                  .hard = kFactorHard,
                  .plausible = kFactorPlausible,
                  .description = "Drivetrain efficiency eta: scales the stall torque"},
    ParameterInfo{.name = "gearbox_reduction",
                  .member = &Design::gearbox_reduction,
                  .rule = R::positive,
                  .unit = "",
                  .label = "gearbox",
                  .hard = {1e-3, 1e5},
                  .plausible = {0.5, 500},
                  .description = "Gearbox reduction G: motor turns per gearbox output turn"},
    ParameterInfo{.name = "front_wheel_diameter_in",
                  .member = &Design::front_wheel_diameter_in,
                  .rule = R::positive,
                  .unit = "in",
                  .label = "front wheel in",
                  .hard = kLengthHardIn,
                  .plausible = kWheelPlausibleIn,
                  .description = "Front wheel diameter, 2 r_fw"},
    ParameterInfo{.name = "front_pulley_teeth",
                  .member = &Design::front_pulley_teeth,
                  .rule = R::positive,
                  .unit = "teeth",
                  .label = "front pulley T",
                  .hard = kTeethHard,
                  .plausible = kTeethPlausible,
                  .description = "Front belt's driven (wheel) pulley, T_fp",
                  .is_integer = true},
    ParameterInfo{.name = "front_motor_pulley_teeth",
                  .member = &Design::front_motor_pulley_teeth,
                  .rule = R::positive,
                  .unit = "teeth",
                  .label = "front motor pulley T",
                  .hard = kTeethHard,
                  .plausible = kTeethPlausible,
                  .description = "Front belt's driving (gearbox-side) pulley",
                  .is_integer = true},
    ParameterInfo{.name = "rear_wheel_diameter_in",
                  .member = &Design::rear_wheel_diameter_in,
                  .rule = R::positive,
                  .unit = "in",
                  .label = "rear wheel in",
                  .hard = kLengthHardIn,
                  .plausible = kWheelPlausibleIn,
                  .description = "Rear (back) wheel diameter, 2 r_bw"},
    ParameterInfo{.name = "rear_pulley_teeth",
                  .member = &Design::rear_pulley_teeth,
                  .rule = R::positive,
                  .unit = "teeth",
                  .label = "rear pulley T",
                  .hard = kTeethHard,
                  .plausible = kTeethPlausible,
                  .description = "Rear belt's driven (wheel) pulley, T_bp",
                  .is_integer = true},
    ParameterInfo{.name = "rear_motor_pulley_teeth",
                  .member = &Design::rear_motor_pulley_teeth,
                  .rule = R::positive,
                  .unit = "teeth",
                  .label = "rear motor pulley T",
                  .hard = kTeethHard,
                  .plausible = kTeethPlausible,
                  .description = "Rear belt's driving (gearbox-side) pulley",
                  .is_integer = true},
    ParameterInfo{.name = "front_pulley_inertia_kg_m2",
                  .member = &Design::front_pulley_inertia_kg_m2,
                  .rule = R::non_negative,
                  .unit = "kg m^2",
                  .label = "front pulley I kg m^2",
                  .hard = kInertiaHardKgM2,
                  .plausible = kInertiaPlausibleKgM2,
                  .description = "Front driven pulley's inertia I_fp (eq. 44); 0 as the calculator",
                  .is_optional = true},
    ParameterInfo{.name = "rear_pulley_inertia_kg_m2",
                  .member = &Design::rear_pulley_inertia_kg_m2,
                  .rule = R::non_negative,
                  .unit = "kg m^2",
                  .label = "rear pulley I kg m^2",
                  .hard = kInertiaHardKgM2,
                  .plausible = kInertiaPlausibleKgM2,
                  .description = "Rear driven pulley's inertia I_rp (eq. 44); 0 as the calculator",
                  .is_optional = true},
    ParameterInfo{.name = "rotor_inertia_kg_m2",
                  .member = &Design::rotor_inertia_kg_m2,
                  .rule = R::non_negative,
                  .unit = "kg m^2",
                  .label = "rotor I kg m^2",
                  .hard = kInertiaHardKgM2,
                  .plausible = kInertiaPlausibleKgM2,
                  .description = "Motor rotor's inertia I_m (eq. 44); 0 as the calculator",
                  .is_optional = true},
    ParameterInfo{.name = "cog_from_rear_contact_in",
                  .member = &Design::cog_from_rear_contact_in,
                  .rule = R::non_negative,
                  .unit = "in",
                  .label = "p in",
                  .hard = {0, 1e4},
                  .plausible = {0, 48},
                  .description = "p: centre of gravity ahead of the rear wheel's floor contact "
                                 "(with q: the normal loads)",
                  .is_optional = true},
    ParameterInfo{.name = "cog_to_front_contact_in",
                  .member = &Design::cog_to_front_contact_in,
                  .rule = R::non_negative,
                  .unit = "in",
                  .label = "q in",
                  .hard = {0, 1e4},
                  .plausible = {0, 48},
                  .description = "q: centre of gravity behind the front wheel's floor contact "
                                 "(with p: the normal loads)",
                  .is_optional = true},
    // The physical model's (docs/physical-model.md, "Parameters").
    ParameterInfo{.name = "motor_resistance_ohm",
                  .member = &Design::motor_resistance_ohm,
                  .rule = R::positive,
                  .unit = "ohm",
                  .label = "R_m ohm",
                  .hard = {1e-6, 1e3},
                  .plausible = {0.002, 5},
                  .description = "Motor winding resistance R_m, measured phase to phase "
                                 "(physical model; required there)",
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_no_load_current_a",
                  .member = &Design::motor_no_load_current_a,
                  .rule = R::non_negative,
                  .unit = "A",
                  .label = "I_0 A",
                  .hard = {0, 1e4},
                  .plausible = {0, 20},
                  .description = "Motor no-load current I_0 at full throttle (physical model)",
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motors_per_side",
                  .member = &Design::motors_per_side,
                  .rule = R::positive,
                  .unit = "",
                  .label = "motors/side",
                  .hard = {1, 100},
                  .plausible = {1, 4},
                  .description = "Motors n driving each side, each on its own ESC (physical model)",
                  .is_integer = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "battery_resistance_ohm",
                  .member = &Design::battery_resistance_ohm,
                  .rule = R::non_negative,
                  .unit = "ohm",
                  .label = "R_b ohm",
                  .hard = {0, 1e3},
                  .plausible = {0, 0.5},
                  .description = "Pack and wiring resistance R_b, shared by every motor "
                                 "(physical model)",
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "esc_battery_current_limit_a",
                  .member = &Design::esc_battery_current_limit_a,
                  .rule = R::positive,
                  .unit = "A",
                  .label = "battery limit A",
                  .hard = {1e-3, 1e5},
                  .plausible = {1, 1000},
                  .description = "Each ESC's battery-side current limit B; none when left out "
                                 "(physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "rolling_resistance_coefficient",
                  .member = &Design::rolling_resistance_coefficient,
                  .rule = R::non_negative,
                  .unit = "",
                  .label = "C_rr",
                  .hard = {0, 1},
                  .plausible = {0, 0.1},
                  .description = "Rolling resistance coefficient C_rr (physical model)",
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_heat_capacity_j_per_k",
                  .member = &Design::motor_heat_capacity_j_per_k,
                  .rule = R::positive,
                  .unit = "J/K",
                  .label = "C_th J/K",
                  .hard = {1e-3, 1e6},
                  .plausible = {1, 5000},
                  .description = "Heat capacity C_th of one motor's windings, for the sprint's "
                                 "temperature rise (physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    // The match model's (docs/match-model.md, "Parameters").
    ParameterInfo{.name = "motor_winding_to_case_k_per_w",
                  .member = &Design::motor_winding_to_case_k_per_w,
                  .rule = R::positive,
                  .unit = "K/W",
                  .label = "R_wc K/W",
                  .hard = {1e-4, 1e4},
                  .plausible = {0.05, 10},
                  .description = "Thermal resistance R_wc from one motor's windings to its case "
                                 "(physical model; a match needs it)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_case_to_ambient_k_per_w",
                  .member = &Design::motor_case_to_ambient_k_per_w,
                  .rule = R::positive,
                  .unit = "K/W",
                  .label = "R_ca K/W",
                  .hard = {1e-4, 1e4},
                  .plausible = {0.1, 30},
                  .description = "Thermal resistance R_ca from one motor's case to the ambient air "
                                 "(physical model; a match needs it)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_case_heat_capacity_j_per_k",
                  .member = &Design::motor_case_heat_capacity_j_per_k,
                  .rule = R::positive,
                  .unit = "J/K",
                  .label = "C_c J/K",
                  .hard = {1e-3, 1e6},
                  .plausible = {1, 10000},
                  .description = "Heat capacity C_c of one motor's case and stator "
                                 "(physical model; a match needs it)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_resistance_temperature_coefficient_per_k",
                  .member = &Design::motor_resistance_temperature_coefficient_per_k,
                  .rule = R::non_negative,
                  .unit = "1/K",
                  .label = "alpha 1/K",
                  .hard = {0, 0.1},
                  .plausible = {0, 0.01},
                  .description = "Temperature coefficient alpha of the winding resistance, "
                                 "R(T) = R_m (1 + alpha (T - 25 C)); copper's by default "
                                 "(physical model, a match)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "ambient_temperature_c",
                  .member = &Design::ambient_temperature_c,
                  .rule = R::within_hard,
                  .unit = "C",
                  .label = "T_a C",
                  .hard = {-40, 60},
                  .plausible = {0, 45},
                  .description = "Ambient temperature T_a, where a match's motors start "
                                 "(physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "motor_max_winding_temperature_c",
                  .member = &Design::motor_max_winding_temperature_c,
                  .rule = R::positive,
                  .unit = "C",
                  .label = "T_max C",
                  .hard = {1e-3, 1000},
                  .plausible = {60, 250},
                  .description = "The windings' temperature limit T_max, above the ambient; none "
                                 "when left out (physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "battery_capacity_mah",
                  .member = &Design::battery_capacity_mah,
                  .rule = R::positive,
                  .unit = "mAh",
                  .label = "Q mAh",
                  .hard = {1e-3, 1e8},
                  .plausible = {50, 50000},
                  .description = "The pack's capacity Q, for the share of it a match uses; none "
                                 "when left out (physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "wheelbase_in",
                  .member = &Design::wheelbase_in,
                  .rule = R::positive,
                  .unit = "in",
                  .label = "wheelbase in",
                  .hard = kLengthHardIn,
                  .plausible = {1, 60},
                  .description = "Wheelbase L, front to rear axle (physical model; a pivot turn "
                                 "needs it)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "track_width_in",
                  .member = &Design::track_width_in,
                  .rule = R::positive,
                  .unit = "in",
                  .label = "track in",
                  .hard = kLengthHardIn,
                  .plausible = {1, 60},
                  .description = "Track width W_t between the left and right wheels' centre lines "
                                 "(physical model; a pivot turn needs it)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
    ParameterInfo{.name = "yaw_inertia_kg_m2",
                  .member = &Design::yaw_inertia_kg_m2,
                  .rule = R::positive,
                  .unit = "kg m^2",
                  .label = "J kg m^2",
                  .hard = {1e-9, 1e5},
                  .plausible = {1e-5, 50},
                  .description = "The robot's yaw inertia J about its centre; by default a uniform "
                                 "plate over the wheels' footprint, W (L^2 + W_t^2) / 12 "
                                 "(physical model)",
                  .is_optional = true,
                  .only_in_model = DriveModel::physical},
};

// Shortest round-trip text ("0.0635", "60"), as format_value writes numbers.
std::string number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

// A bound or a converted length, to `digits` significant digits: "100000", "0.001", "2.362".
std::string rounded(double x, int digits = 6) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string with_unit(const std::string& text, std::string_view unit) {
  return unit.empty() ? text : text + " " + std::string(unit);
}

std::string_view describe(ParameterRule rule) noexcept {
  switch (rule) {
    case R::positive:
      return "> 0";
    case R::unit_interval:
      return "in (0, 1]";
    case R::non_negative:
      return ">= 0";
    case R::within_hard:
      return "within its bounds";
  }
  return "";
}

bool meets(ParameterRule rule, double value) noexcept {
  switch (rule) {
    case R::positive:
      return value > 0.0;
    case R::unit_interval:
      return value > 0.0 && value <= 1.0;
    case R::non_negative:
      return value >= 0.0;
    case R::within_hard:
      return true;
  }
  return false;
}

// The metric slips that make a length in inches plausible: "60 mm = 2.362 in".
std::string unit_slips(const ParameterInfo& info, double value) {
  struct Slip {
    std::string_view unit;
    double inches_per_unit;
  };
  constexpr Slip kSlips[] = {{"mm", 1 / 25.4}, {"cm", 1 / 2.54}, {"m", 1 / 0.0254}};
  std::string out;
  for (const Slip& s : kSlips) {
    const double inches = value * s.inches_per_unit;
    if (!info.plausible.contains(inches)) continue;
    out += (out.empty() ? "" : " or ") + number(value) + " " + std::string(s.unit) + " = " +
           rounded(inches, 4) + " in";
  }
  return out.empty() ? out : "; a metric length written in inches? " + out;
}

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

std::string parameter_rule_violation(const ParameterInfo& info, double value) {
  if (info.rule == R::within_hard && !(std::isfinite(value) && info.hard.contains(value))) {
    return "must be from " +
           with_unit(rounded(info.hard.min) + " to " + rounded(info.hard.max), info.unit) +
           (std::isfinite(value) ? "" : " and finite");
  }
  if (!std::isfinite(value) || !meets(info.rule, value)) {
    return "must be " + std::string(describe(info.rule)) +
           (std::isfinite(value) ? "" : " and finite");
  }
  if (info.is_integer && value != std::floor(value)) return whole_number_rule(info);
  if (value > info.hard.max) {
    return "must be <= " + with_unit(rounded(info.hard.max), info.unit) +
           ": beyond that the model's arithmetic is meaningless";
  }
  if (value < info.hard.min) {
    return "must be >= " + with_unit(rounded(info.hard.min), info.unit) +
           ": below that the model's arithmetic is meaningless";
  }
  return {};
}

std::string describe_rule(const ParameterInfo& info) {
  const std::string range = rounded(info.hard.min) + " to " + rounded(info.hard.max);
  return with_unit(info.is_integer ? "whole, " + range : range, info.unit);
}

std::string describe_plausible_range(const ParameterInfo& info) {
  return with_unit(rounded(info.plausible.min) + " to " + rounded(info.plausible.max), info.unit);
}

std::string implausibility(const ParameterInfo& info, double value) {
  if (info.plausible.contains(value)) return {};
  std::string out =
      "outside the plausible range for a robot drive, " + describe_plausible_range(info);
  if (info.unit == "in") out += unit_slips(info, value);
  return out;
}

std::optional<double> default_value(const ParameterInfo& info) noexcept {
  const double value = Design{}.*info.member;
  if (is_not_given(info, value)) return std::nullopt;  // p, q, B, C_th: not given
  if (info.member == &Design::motor_resistance_ohm) return std::nullopt;  // required, no default
  return value;
}

}  // namespace drivesweep
