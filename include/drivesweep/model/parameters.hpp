#pragma once
// The table of design parameters: stable names (docs/study-format.md), where each lives in Design,
// the physical rule its value must meet, and what a user is told about it (unit, description, the
// plausible range of a robot drive). One table serves study files, --set, CSV columns, JSON
// fields, `drivesweep list parameters` and the study schema, so none of them can drift apart.
// A parameter is added with one entry in the table (parameters.cpp); its default is Design's.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_model.hpp"

namespace drivesweep {

enum class ParameterRule {
  positive,       // > 0
  unit_interval,  // in (0, 1]
  non_negative,   // >= 0
  within_hard,    // any value within the hard bounds (a temperature in C)
};

// The closed interval [min, max].
struct ValueRange {
  double min = 0.0;
  double max = 0.0;
  [[nodiscard]] bool contains(double x) const noexcept { return x >= min && x <= max; }
};

struct ParameterInfo {
  std::string_view name;
  double Design::*member;
  ParameterRule rule;
  std::string_view unit;   // as in the name ("lb", "in", "rpm/V", "teeth"); "" if dimensionless
  std::string_view label;  // short human label with unit, for console tables
  // Beyond these bounds (inside the rule) the numbers describe no drive and the model's
  // arithmetic is meaningless: an error.
  ValueRange hard;
  // What a robot drive plausibly has, fairyweight to FRC and heavyweight: outside it, a warning.
  ValueRange plausible;
  std::string_view description;  // one line, for `drivesweep list parameters` and the schema
  bool is_integer = false;       // tooth counts, motors
  bool is_optional = false;      // left out of tables unless set (inertias, centre of gravity)
  // The one drive model that uses the parameter; none: both do.
  std::optional<DriveModel> only_in_model = std::nullopt;
};

[[nodiscard]] std::span<const ParameterInfo> parameter_table() noexcept;
[[nodiscard]] const ParameterInfo* find_parameter(std::string_view name) noexcept;

// Whether `model` uses the parameter (a study of that model may set it).
[[nodiscard]] bool uses(DriveModel model, const ParameterInfo& info) noexcept;
// Why a study of `model` may not set the parameter, for messages ("needs \"model\":
// \"physical\" ..."); empty when it may.
[[nodiscard]] std::string model_rule_violation(DriveModel model, const ParameterInfo& info);
// The parameter's value means "not given" (an optional p, q, battery current limit or heat
// capacity left out).
[[nodiscard]] bool is_not_given(const ParameterInfo& info, double value) noexcept;

// "must be > 0" etc.; empty when the value meets the rule, is a whole number where the parameter
// needs one and lies within its hard bounds (NaN never does).
[[nodiscard]] std::string parameter_rule_violation(const ParameterInfo& info, double value);

// "must be a whole number of teeth" or "... of motors".
[[nodiscard]] std::string whole_number_rule(const ParameterInfo& info);

// The values the rule and the hard bounds allow, for lists: "0.001 to 10000 in",
// "whole, 1 to 10000 teeth".
[[nodiscard]] std::string describe_rule(const ParameterInfo& info);

// "0.5 to 12 in": the plausible range with its unit.
[[nodiscard]] std::string describe_plausible_range(const ParameterInfo& info);

// For a value that meets the rule: empty when it is plausible, else why it is not, for a
// warning: "outside the plausible range for a robot drive, 0.5 to 12 in; millimetres for
// inches? 60 mm = 2.362 in" (a length names the unit slips that would make it plausible).
[[nodiscard]] std::string implausibility(const ParameterInfo& info, double value);

// The value a study or design that leaves the parameter out takes (Design's, the spec's
// Table 5), or nullopt for an optional parameter that is then not given (p, q, B, C_th) and for
// the physical model's required motor_resistance_ohm.
[[nodiscard]] std::optional<double> default_value(const ParameterInfo& info) noexcept;

}  // namespace drivesweep
