#pragma once
// The table of design parameters: stable names (product.md), where each lives in Design,
// and the physical rule its value must meet. One table serves study files, --set, CSV columns
// and JSON fields, so the names cannot drift apart.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "drivesweep/model/design.hpp"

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
  bool is_integer;         // tooth counts
  bool is_optional;        // left out of tables unless set (inertias, centre of gravity)
  std::string_view label;  // short human label with unit, for console tables
};

[[nodiscard]] std::span<const ParameterInfo> parameter_table() noexcept;
[[nodiscard]] const ParameterInfo* find_parameter(std::string_view name) noexcept;

// "must be > 0" etc.; empty when the value meets the rule (NaN never does).
[[nodiscard]] std::string parameter_rule_violation(const ParameterInfo& info, double value);

// Description of the rule for messages: "> 0", "in (0, 1]", ">= 0".
[[nodiscard]] std::string_view describe(ParameterRule rule) noexcept;

}  // namespace drivesweep
