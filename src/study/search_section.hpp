#pragma once
// Reads the "search" section of a study for `"method": "nlopt"` (the loader calls it): strict
// keys with did-you-mean hints, every value checked, each problem naming file, pointer, value
// and rule.

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/search_options.hpp"

namespace drivesweep {

// `section` is the study's /search; fills `out` and reports problems to the field's Diagnostics.
void read_nlopt_search_section(const JsonField& section, SearchOptions& out);

}  // namespace drivesweep
