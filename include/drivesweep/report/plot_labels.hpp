#pragma once
// Axis labels with units for the plots: "front wheel diameter (in)", "time to 16 ft (s)".

#include <string>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The parameter's name in words and its unit from the name's suffix (the naming rule: units
// in the name); "(dimensionless)" for friction, efficiency and the like.
// with_unit false: the words alone, for titles ("front wheel diameter").
[[nodiscard]] std::string axis_label(const ParameterInfo& p, bool with_unit = true);
// The metric in words with its unit; time_to_distance_s names the study's distance.
[[nodiscard]] std::string axis_label(Metric m, const Study& study, bool with_unit = true);
// A value with the metric's unit, for captions: "0.183 s", "133.45 N".
[[nodiscard]] std::string with_unit(Metric m, const Study& study, const std::string& value);

}  // namespace drivesweep
