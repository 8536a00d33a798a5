#pragma once
// Reads a study's or design file's "match" block (docs/match-model.md):
//   "match": {"duration_s": 150, "cycle": [{"sprint_ft": 16}, {"push_s": 3}, {"turn_deg": 180}]}
// strictly, as the rest of the file, and checks what a match needs of the rest of it.

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/match_inputs.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// What the file gives that the match model's metrics need (`root` is its top level): a parameter
// the file gives counts, valid or not, so that one that failed to read is not reported as
// missing too.
[[nodiscard]] MatchModelInputs given_match_model_inputs(const JsonField& root, const Study& study);

// Reads the file's /match, when it has one, into study.simulation.match, and reports its problems:
// unknown keys, a duration, distance, angle or time that is not > 0, an empty cycle, a segment
// without exactly one key; a spec-model study (unless its model failed to read, model_known
// false); a thermal network parameter missing; a turn without the wheels' footprint. Checks
// motor_max_winding_temperature_c above ambient_temperature_c in every design, and sets
// study.simulation.match_model_metrics (wants_match_model_metrics). Call it once the other
// sections are read.
void read_match_section(const JsonField& root, bool model_known, Study& study);

}  // namespace drivesweep
