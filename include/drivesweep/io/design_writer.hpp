#pragma once
// A single design as a design JSON file (a study whose parameters are all scalars), the format
// `drivesweep import` writes and `drivesweep simulate` reads.

#include <string>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// Every non-optional parameter, plus the optional ones that differ from "not given" / 0.
[[nodiscard]] std::string design_json(const std::string& name, const Design& d,
                                      const SimulationSettings& s);

}  // namespace drivesweep
