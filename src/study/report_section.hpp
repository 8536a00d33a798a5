#pragma once
// Reads a study's "report" block (include/drivesweep/study/report_options.hpp) as strictly as
// the rest of the study: unknown keys get a did-you-mean hint, every problem names the file,
// the JSON pointer, the value and the rule, and all of them are collected at once.

#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/study/study.hpp"
#include "study/metric_needs.hpp"

namespace drivesweep {

// `report` is the value of /report in the study at `path`. Call it after the parameters and the
// objective are read: it checks that a Pareto metric's needs are met (`given` says what the
// study gives) and that a sensitivity parameter is one the study holds fixed. Fills
// study.report; adds problems to diag.
void read_report_section(const nlohmann::json& report, const std::string& path,
                         const MetricInputs& given, Study& study, Diagnostics& diag);

}  // namespace drivesweep
