#pragma once
// Parameters and metrics as JSON objects under their documented names. Values that cannot be
// computed or were not reached are null, booleans are true/false: no NaN or infinity is written.

#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

[[nodiscard]] nlohmann::ordered_json parameters_json(
    const Design& d, const std::vector<const ParameterInfo*>& which);
[[nodiscard]] nlohmann::ordered_json metrics_json(const Metrics& m,
                                                  const std::vector<Metric>& which);

}  // namespace drivesweep
