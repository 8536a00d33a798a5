#pragma once
// Reads a study's /constraints/belts (docs/study-format.md): strict keys with
// did-you-mean hints, every value checked, each problem naming file, pointer, value and rule.

#include <optional>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/belt_drive.hpp"

namespace drivesweep {

// `section` is /constraints/belts; nullopt after a problem, reported to the field's Diagnostics.
[[nodiscard]] std::optional<Belts> read_belts_section(const JsonField& section);

// Reports at `belt_place` (/constraints/belts/front or rear) a centre distance at which even the
// smallest pulleys of the study touch: smallest_pulley_teeth and smallest_motor_pulley_teeth
// are the fewest teeth the axle's wheel and motor pulleys take.
void check_belt_clearance(const JsonPlace& belt_place, const BeltDrive& belt,
                          double smallest_pulley_teeth, double smallest_motor_pulley_teeth);

}  // namespace drivesweep
