#pragma once
// The parts a study chooses from (docs/parts-and-belts.md): named entries grouped by kind, each
// setting the same parameters of its kind, with an optional mass, count per robot, source and
// notes.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

// The most of one part a robot may carry ("per_robot").
inline constexpr double kMostPerRobot = 1000;

struct Part {
  std::string name;
  std::vector<double> values;  // one per parameter of its kind, in the same order
  std::optional<double> mass_g;
  std::optional<double> per_robot;  // how many the robot carries; none: parts_per_robot's rule
  std::string source, notes;
};

struct PartKind {
  std::string name;                              // "motor"
  std::vector<const ParameterInfo*> parameters;  // in parameter_table order
  std::vector<Part> parts;                       // in the file's order

  // Whether the kind sets the motor: its mass counts once per motor.
  [[nodiscard]] bool is_motor() const noexcept;
  [[nodiscard]] const Part* find(std::string_view part_name) const noexcept;
};

struct PartCatalog {
  std::string source;  // the parts file's name as the study gives it; "" when inline
  std::vector<PartKind> kinds;

  [[nodiscard]] const PartKind* find(std::string_view kind_name) const noexcept;
};

}  // namespace drivesweep
