#pragma once
// The JSON Schema (draft-07) of study and design files, for editors' completion and checks and
// for other tools: `drivesweep schema` prints it, and schema/study.schema.json is its copy.
// The parameter and metric names, units, descriptions and bounds come from the tables the loader
// reads with (parameters.hpp, metrics.hpp, nlopt_algorithms.hpp); the sections' structure is the
// loader's (study_loader.cpp), and tests check that the two agree on every shipped study and on
// the bad-input corpus. What only the loader can check (a range's from <= to, same_as cycles,
// the grid's size, metric needs) the schema leaves to it.

#include <nlohmann/json.hpp>

namespace drivesweep {

[[nodiscard]] nlohmann::ordered_json study_schema();

}  // namespace drivesweep
