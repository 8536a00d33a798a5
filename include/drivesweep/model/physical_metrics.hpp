#pragma once
// Every metric of the physical model (docs/physical-model.md, "Metrics") for one design:
// compute_metrics with SimulationSettings::model == DriveModel::physical. The kept metrics on the
// physical curve, and the sprint's pack and motor figures over the motion from rest to the distance
// (to total_time_s when it is not reached, or when no distance is asked for).

#include <optional>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// Preconditions: validate(d, DriveModel::physical) finds nothing.
[[nodiscard]] Metrics compute_physical_metrics(const Design& d, const SimulationSettings& s,
                                               std::optional<double> distance_m,
                                               Axle axle = Axle::front) noexcept;

}  // namespace drivesweep
