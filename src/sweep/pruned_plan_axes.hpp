#pragma once
// How the pruned plan classes a grid's axes: the wheels (what the ride height sees), the rear
// belt (with the wheels and the front axle, what decides the wheel-speed match) and the outer
// axes, of which the kinematic ones set the gearbox or a belt.

#include <cstddef>
#include <optional>

#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep {

enum class AxisClass { outer, wheels, rear };

[[nodiscard]] AxisClass class_of(const ParameterInfo* p);
// The class of varying axis k and its followers; none when a part axis spans classes.
[[nodiscard]] std::optional<AxisClass> class_of(const Grid& grid, std::size_t k);
// Whether the parameter's values vary over the grid (its own axis's, or a part axis's).
[[nodiscard]] bool is_varying(const Study& study, const ParameterInfo* p);
// Whether varying axis k (with its followers) sets the gearbox or a belt, itself or through a
// same_as link.
[[nodiscard]] bool is_kinematic(std::size_t k, const Grid& grid);

}  // namespace drivesweep
