#pragma once
// Reads the "search" section of a study for `"method": "nlopt"` (the loader calls it): strict
// keys with did-you-mean hints, every value checked, each problem naming file, pointer, value
// and rule.

#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/search/search_options.hpp"

namespace drivesweep {

void read_nlopt_search_section(const nlohmann::json& section, const std::string& path,
                               Diagnostics& diag, SearchOptions& out);

}  // namespace drivesweep
