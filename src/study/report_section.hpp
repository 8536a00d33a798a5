#pragma once
// Reads a study's "report" block (include/drivesweep/study/report_options.hpp) as strictly as
// the rest of the study: unknown keys get a did-you-mean hint, every problem names the file,
// the JSON pointer, the value and the rule, and all of them are collected at once.

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/study.hpp"
#include "study/metric_needs.hpp"

namespace drivesweep {

// `report` is the study's /report. Call it after the parameters and the objective are read: it
// checks that a Pareto metric's needs are met (`given` says what the study gives) and that a
// sensitivity parameter is one the study holds fixed. Fills study.report; reports problems to
// the field's Diagnostics.
void read_report_section(const JsonField& report, const MetricInputs& given, Study& study);

}  // namespace drivesweep
