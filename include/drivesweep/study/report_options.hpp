#pragma once
// The study's "report" block (issue 6): what a design review gets beyond the ranked table.
//   "report": {"pareto": [{"minimize": METRIC} | {"maximize": METRIC}, ...],
//              "sensitivity": {PARAMETER: [low, high], ...}, "plots": true | false,
//              "html": true | false}

#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

// One metric of the Pareto front and the direction that is better.
struct ParetoMetric {
  Metric metric = Metric::time_to_distance_s;
  bool maximize = false;
};

// An uncertain parameter and the two values the sensitivity table tries, one at a time.
// Both are in the parameter's physical range and low < high.
struct SensitivityRange {
  const ParameterInfo* parameter = nullptr;
  double low = 0;
  double high = 0;
};

struct ReportOptions {
  std::vector<ParetoMetric> pareto;           // empty (no front) or at least two metrics
  std::vector<SensitivityRange> sensitivity;  // in parameter_table order
  bool plots = false;                         // also set by `drivesweep run --plots`
  bool html = false;                          // report.html; also set by `drivesweep run --html`
};

}  // namespace drivesweep
