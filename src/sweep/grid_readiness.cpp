#include "drivesweep/sweep/grid_readiness.hpp"

#include <string>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep {

void check_grid_ready(const Study& study, double max_designs) {
  Diagnostics diag;
  if (!study.objective) {
    diag.add(study.path + ": /objective: missing; a run ranks designs by an objective, e.g. " +
             "{\"minimize\": \"time_to_distance_s\", \"distance_ft\": 16}");
  }
  for (const ParameterAxis& axis : study.axes) {
    if (axis.continuous) {
      diag.add(study.path + ": /parameters/" + std::string(axis.parameter->name) + " = " +
               axis.written + "; a grid search needs discrete values: add \"step\" or \"count\"");
    }
  }
  diag.throw_if_any();
  const double size = raw_grid_size(study);
  if (size > max_designs) {
    diag.add(study.path + ": /parameters: the raw grid has " + format_significant(size, 4) +
             " designs, more than --max-designs (" + format_significant(max_designs, 4) +
             "); narrow a range, coarsen a step, or raise --max-designs");
  }
  diag.throw_if_any();
}

}  // namespace drivesweep
