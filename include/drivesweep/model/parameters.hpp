#pragma once
// The table of design parameters: stable names (product.md), where each lives in Design,
// and the physical rule its value must meet. One table serves study files, --set, CSV columns
// and JSON fields, so the names cannot drift apart.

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
};

struct ParameterInfo {
  std::string_view name;
  double Design::*member;
  ParameterRule rule;
  bool is_integer;         // tooth counts, motors
  bool is_optional;        // left out of tables unless set (inertias, centre of gravity)
  std::string_view label;  // short human label with unit, for console tables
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

// "must be > 0" etc.; empty when the value meets the rule (NaN never does). A whole-number
// parameter says of what: "must be a whole number of teeth" (see whole_number_rule).
[[nodiscard]] std::string parameter_rule_violation(const ParameterInfo& info, double value);

// "must be a whole number of teeth" or "... of motors".
[[nodiscard]] std::string whole_number_rule(const ParameterInfo& info);

// Description of the rule for messages: "> 0", "in (0, 1]", ">= 0".
[[nodiscard]] std::string_view describe(ParameterRule rule) noexcept;

}  // namespace drivesweep
