#pragma once
// `drivesweep run` for a study with "search": {"method": "nlopt"}: the NLopt search, its three
// result files and the console summary.

#include <filesystem>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"

namespace drivesweep::cli {

// evaluation: the run's judges, of the study to search (built once by run, which checked the
// study with it); max_designs: --max-designs; plots, html: --plots, --html were given (a warning: a
// search draws none); progress: the progress line is shown (stderr is a terminal, no --quiet).
// Returns the exit code: 0, 1 (nothing feasible: names the constraint that binds, or says that
// the evaluation budget was spent before anything feasible was found) or 130
// (interrupted: what was found is written, marked "interrupted"). Throws OutputError.
int run_nlopt_search(const StudyEvaluation& evaluation, const std::filesystem::path& dir,
                     double max_designs, bool plots, bool html, bool progress);

}  // namespace drivesweep::cli
