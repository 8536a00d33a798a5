#pragma once
// Reads a study's "baseline": the design the results are compared with, given as an object of
// parameter values or as the name of a design file (the file `simulate` reads, relative to the
// study). Read after the rest of the study: the baseline starts from the study's base design.

#include <optional>

#include <nlohmann/json.hpp>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/study.hpp"
#include "study/study_givens.hpp"

namespace drivesweep {

// `v` is /baseline. Sets study.baseline when the baseline's design meets every rule; reports its
// problems to `diagnostics` (a design file's at /baseline, each with its place in that file), and
// nothing more when the study has problems of its own already. `document` receives a design
// file's JSON, which the study's hash covers.
void read_baseline(const JsonField& v, const StudyGivens& givens, Diagnostics& diagnostics,
                   Study& study, std::optional<nlohmann::json>& document);

}  // namespace drivesweep
