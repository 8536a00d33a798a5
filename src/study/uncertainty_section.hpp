#pragma once
// Reads a study's "uncertainty" block (docs/study-format.md): strict keys with
// did-you-mean hints, every value checked against its parameter's rule, each problem naming
// file, pointer, value and rule.

#include <optional>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/study/uncertainty.hpp"

namespace drivesweep {

// `section` is /uncertainty; `study` holds the parameters already read (an uncertain parameter
// must not be a design choice) and `model_known` says whether its model was read (which
// parameters the model allows). Nullopt after a problem, reported to the field's Diagnostics.
[[nodiscard]] std::optional<Uncertainty> read_uncertainty_section(const JsonField& section,
                                                                  const Study& study,
                                                                  bool model_known);

}  // namespace drivesweep
