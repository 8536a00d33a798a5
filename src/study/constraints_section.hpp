#pragma once
// Reads a study's "constraints": the ride height, the wheel-speed match, the belts, the weight
// budget and the limits on metrics.

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/study.hpp"
#include "study/study_givens.hpp"

namespace drivesweep {

// `v` is /constraints. Call it after the parameters are read: the weight budget sets the base
// design's total_weight_lb, which the study may then not give. Fills study.constraints; reports
// problems to the field's Diagnostics.
void read_constraints_section(const JsonField& v, const StudyGivens& givens, Study& study);

}  // namespace drivesweep
