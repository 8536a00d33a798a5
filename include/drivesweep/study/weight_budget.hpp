#pragma once
// The "weight" constraint (docs/study-format.md): the robot's mass is a base mass plus
// the masses of the parts a design chooses, and designs heavier than the budget are rejected.

#include <optional>

#include "drivesweep/model/design.hpp"

namespace drivesweep {

inline constexpr double kPoundsPerGram = 1.0 / 453.59237;

struct WeightBudget {
  double base_lb = 0;  // everything but the chosen parts
  double max_lb = 0;   // the weight class
};

// How many of one chosen part a robot carries: what its entry says ("per_robot"), else one per
// side (two sides), and a motor once per motor of a side.
[[nodiscard]] inline double parts_per_robot(std::optional<double> per_robot, bool per_motor,
                                            const Design& d) noexcept {
  if (per_robot) return *per_robot;
  return per_motor ? 2.0 * d.motors_per_side : 2.0;
}

// The pounds one chosen part adds to the robot: its mass in grams times how many it carries.
[[nodiscard]] inline double part_weight_lb(double mass_g, std::optional<double> per_robot,
                                           bool per_motor, const Design& d) noexcept {
  return mass_g * kPoundsPerGram * parts_per_robot(per_robot, per_motor, d);
}

}  // namespace drivesweep
