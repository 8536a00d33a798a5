#pragma once
// The console summary `drivesweep run` prints once a run's files are written, for a grid run
// and an NLopt search alike.

#include <filesystem>
#include <string>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep::cli {

// On stdout: the study and its objective, `method_lines` (an NLopt search's own lines, or ""),
// the counts of each constraint's rejections, the ranked table and the files written to `dir`.
void print_run_summary(const Study& study, const SweepResult& result,
                       const std::string& method_lines, const std::filesystem::path& dir);

}  // namespace drivesweep::cli
