// The rules of parameter_table()'s entries, checked and worded: whether a model uses a
// parameter, what a value breaks, its ranges in words and its default.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {
namespace {

using R = ParameterRule;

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
