#pragma once
// Reads /constraints/weight: {"base_lb", "max_lb"}, the robot's mass without its chosen parts
// and the weight class it must make.

#include <optional>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/weight_budget.hpp"

namespace drivesweep {

// The budget `v` gives, or nullopt after reporting its problems: unknown or missing keys, a mass
// that is not > 0, a budget below the base.
[[nodiscard]] std::optional<WeightBudget> read_weight_section(const JsonField& v);

}  // namespace drivesweep
