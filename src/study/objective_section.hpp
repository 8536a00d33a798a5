#pragma once
// Reads a study's "objective": the metric to minimize or maximize, its distance (for
// time_to_distance_s), its statistic across an uncertain study's scenarios and its tie-break.

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// `v` is /objective. Fills study.objective and study.distance_m; reports problems to the
// field's Diagnostics.
void read_objective_section(const JsonField& v, Study& study);

}  // namespace drivesweep
