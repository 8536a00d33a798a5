#pragma once
// The match model's metrics in a design's Metrics (docs/match-model.md, "Metrics"): the push and
// the pivot turn of every physical design, and those over the settings' match when there is one.

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// Sets every metric is_match_model_metric names in m. A metric whose inputs the design lacks is
// NaN (the time to the winding limit without the thermal network and T_max, the turn's without
// the footprint, a match's without s.match); a match that is unreachable leaves its metrics NaN;
// a time to the winding limit that never comes, and a half turn the robot cannot make, are
// +infinity. Preconditions: s.model is physical and validate(d, DriveModel::physical) finds
// nothing.
void set_match_model_metrics(const Design& d, const SimulationSettings& s, Metrics& m) noexcept;

}  // namespace drivesweep
