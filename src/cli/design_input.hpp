#pragma once
// The one design `simulate` works on: the built-in default, a design JSON, or the spec
// calculator's template, with --set overrides applied.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep::cli {

struct DesignInput {
  std::string source;  // the file, or "built-in default (spec Table 5)"
  std::string name;
  Design design;
  SimulationSettings settings;
  std::shared_ptr<const Match> match;  // the design file's, which settings.match points to
  std::optional<double> distance_m;    // from the file's objective
  std::vector<std::string> warnings;   // the file's and --set's implausible values
  // The {"from", "to"} intervals of the parameters the caller let be one (fit's bounds); the
  // design holds each one's midpoint.
  std::vector<std::pair<const ParameterInfo*, ValueRange>> intervals;
};

// A file that is not JSON but reads like the old calculator's template is read as one.
[[nodiscard]] bool is_template_file(const std::string& path);

// Throws InputError. A JSON file must be a study whose parameters are all scalars.
[[nodiscard]] DesignInput load_design_input(const std::optional<std::string>& file);
// The same, where a study's parameter named in `may_be_interval` may be a continuous
// {"from", "to"} interval (DesignInput::intervals).
[[nodiscard]] DesignInput load_design_input(const std::optional<std::string>& file,
                                            const std::vector<std::string>& may_be_interval);

// Applies NAME=VALUE overrides, each checked against the parameter's rule; throws InputError
// listing every bad one. An implausible value adds a warning.
void apply_overrides(DesignInput& input, const std::vector<std::string>& assignments);

}  // namespace drivesweep::cli
